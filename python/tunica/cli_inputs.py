"""Command line tool ``tunica-inputs``: where the decks are, a copy of them, and the variables a
deck declares.

Examples::

    tunica-inputs                                  # print the folder of the installed decks
    lmp -in $(tunica-inputs)/stretch_circ.in       # run the main job from anywhere
    tunica-inputs --copy mydecks                   # copy them, to edit
    tunica-inputs --variables stretch_circ.in      # every -var the deck reads, with defaults
    tunica-inputs --variables stretch_axial.in --model jkr_sec41
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from . import decks, inputs_dir


def main(argv: list[str] | None = None) -> int:
    """Run ``tunica-inputs``; returns the exit status (0, or 2 on bad input)."""
    parser = argparse.ArgumentParser(prog="tunica-inputs", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("--copy", metavar="DIR", help="copy the decks and layers to DIR (new)")
    parser.add_argument("--variables", metavar="DECK",
                        help="list the variables DECK (a file of the folder, or a path) declares")
    parser.add_argument("--model", help="with --variables: the model whose coefficients to list")
    args = parser.parse_args(argv)
    folder = inputs_dir()
    if not (folder / "system" / "cells.in").is_file():
        print(f"ERROR: no decks in {folder} (reinstall the package, or set TUNICA_INPUTS)",
              file=sys.stderr)
        return 2
    if args.copy:
        target = Path(args.copy)
        if target.exists():
            print(f"ERROR: {target} exists already; give a new folder", file=sys.stderr)
            return 2
        shutil.copytree(folder, target)
        print(f"copied {folder} -> {target}")
        return 0
    if args.variables:
        deck = Path(args.variables)
        if not deck.is_file():
            deck = folder / args.variables
        if not deck.is_file():
            print(f"ERROR: no deck {args.variables} (in the working directory or {folder})",
                  file=sys.stderr)
            return 2
        try:
            params = decks.deck_params(deck, model=args.model)
        except (OSError, ValueError) as err:
            print(f"ERROR: {err}", file=sys.stderr)
            return 2
        print(decks.describe(params))
        return 0
    print(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
