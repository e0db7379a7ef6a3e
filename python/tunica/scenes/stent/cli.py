"""Command line tool ``tunica-stent``.

``tunica-stent struts --data TUBE.data -o struts.in [pattern options]``: mark the cells of a
tube that touch the struts of a ring-and-link stent (:mod:`tunica.scenes.stent.pattern`) and
write them as LAMMPS ``group struts`` lines (what ``inputs/protocols/stent/struts.in`` reads).

``tunica-stent report OUT``: the figures and numbers of a finished stent run with output
prefix OUT (:mod:`tunica.scenes.stent.report`).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from ... import formats
from .pattern import RingLinkPattern, strut_cells

IDS_PER_LINE = 40


def group_lines(ids: np.ndarray, name: str = "struts") -> str:
    """LAMMPS lines defining group `name` as the atoms `ids` (an empty group if none)."""
    ids = np.asarray(ids, dtype=np.int64).ravel()
    lines = [f"group {name} empty"]
    for a in range(0, len(ids), IDS_PER_LINE):
        lines.append(f"group {name} id " + " ".join(str(i) for i in ids[a:a + IDS_PER_LINE]))
    return "\n".join(lines) + "\n"


def pattern_from_args(args: argparse.Namespace, centre: float) -> RingLinkPattern:
    """The pattern the options describe, on the inner surface of radius --inner-radius."""
    return RingLinkPattern(circumference=2.0 * np.pi * args.inner_radius, rings=args.rings,
                           crowns=args.crowns, ring_height=args.ring_height,
                           link_length=args.link_length, links=args.links,
                           strut_width=args.strut_width, centre=centre, phase=args.phase)


def add_pattern_options(p: argparse.ArgumentParser) -> None:
    """The pattern options (defaults those of protocols/stent/struts.in)."""
    p.add_argument("--inner-radius", type=float, default=1400.0,
                   help="radius of the inner surface the pattern is drawn on [um] (1400)")
    p.add_argument("--rings", type=int, default=2, help="zig-zag rings (2)")
    p.add_argument("--crowns", type=int, default=8, help="peaks per ring (8)")
    p.add_argument("--ring-height", type=float, default=800.0,
                   help="axial valley-to-peak height of a ring [um] (800)")
    p.add_argument("--link-length", type=float, default=300.0,
                   help="axial gap between rings, bridged by links [um] (300)")
    p.add_argument("--links", type=int, default=3, help="links per gap (3)")
    p.add_argument("--strut-width", type=float, default=90.0, help="strut width [um] (90)")
    p.add_argument("--reach", type=float, default=0.0,
                   help="extra reach beyond the strut edge [um] (0)")
    p.add_argument("--phase", type=float, default=0.0,
                   help="shift of the pattern along the circumference [um] (0)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="tunica-stent", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    st = sub.add_parser("struts", help="the cells a strut pattern touches, as group lines")
    st.add_argument("--data", required=True, help="data file of the tube (with Reference)")
    st.add_argument("-o", "--output", required=True, help="include file to write")
    add_pattern_options(st)
    rep = sub.add_parser("report", help="figures and numbers of a stent run")
    rep.add_argument("out", help="output prefix of the run")
    rep.add_argument("--figures", default=None,
                     help="folder of the figures (default: next to the run's files)")
    return parser


def struts_main(args: argparse.Namespace) -> int:
    """``tunica-stent struts``."""
    data = formats.read_data(args.data)
    if data.reference is None or data.layer is None:
        raise ValueError(f"data file {args.data} has no Reference section")
    x = data.reference[:, 0]
    centre = 0.5 * (x.min() + x.max())
    pattern = pattern_from_args(args, centre)
    mask = strut_cells(data.reference, data.layer, args.inner_radius, pattern, args.reach)
    ids = data.ids[mask]
    header = (f"# protocols/stent/struts: {len(ids)} cells under a ring-and-link stent: "
              f"{pattern.rings} rings x {pattern.crowns} crowns, ring height "
              f"{pattern.ring_height:g} um, link length {pattern.link_length:g} um, "
              f"{pattern.links} links per gap, strut width {pattern.strut_width:g} um, reach "
              f"{args.reach:g} um, phase {pattern.phase:g} um, on R_in = {args.inner_radius:g} um"
              f" (x centre {centre:.6g} um)\n")
    formats.write_text_atomic(args.output, header + group_lines(ids))
    print(f"tunica-stent struts: {len(ids)} strut cells -> {args.output}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run ``tunica-stent``; exit status 0, or 2 on bad input."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "struts":
            return struts_main(args)
        from .report import report_main
        return report_main(args)
    except (ValueError, TypeError, OSError) as err:
        print(f"ERROR: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
