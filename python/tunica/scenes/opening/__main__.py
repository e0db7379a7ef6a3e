"""``python -m tunica.scenes.opening OUT [OUT ...] [--figure FILE]``: measure the results of
opening-angle deck runs (output prefixes), optionally draw them (paper Fig. 9)."""

from __future__ import annotations

import argparse
import sys

from . import load, summary


def main(argv: list[str] | None = None) -> int:
    """Print one line per run; returns the exit status (0, or 2 on bad input)."""
    parser = argparse.ArgumentParser(prog="python -m tunica.scenes.opening",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("out", nargs="+", help="output prefix of a run (as -var out)")
    parser.add_argument("--figure", help="picture of the first run, before and after")
    args = parser.parse_args(argv)
    try:
        results = [load(out) for out in args.out]
    except (OSError, ValueError, RuntimeError) as err:
        print(f"ERROR: {err}", file=sys.stderr)
        return 2
    for res in results:
        print(f"{res.out}: {res.geometry}, {summary(res)}")
    if args.figure:
        from .plot import state_figure

        state_figure(results[0], args.figure)
        print(f"figure: {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
