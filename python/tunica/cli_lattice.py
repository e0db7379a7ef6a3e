"""Command line tool ``tunica-lattice``: generate an HCP sample and write a LAMMPS data file.

Examples::

    tunica-lattice strip -o strip.data.gz
    tunica-lattice ring --angle 360 --length 320 -o ring.data
    tunica-lattice tube --length 3000 -o tube.data.gz
    tunica-lattice ring --angle 360 --length 200 --outer-bond-type 2 -o ring_outer.data

Lengths in um. See :mod:`tunica.lattice` for the geometry conventions.
"""

from __future__ import annotations

import argparse
import sys

from . import formats
from . import lattice as lat


def _parser() -> argparse.ArgumentParser:
    """Argument parser with one sub-command per geometry."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-o", "--output", required=True, metavar="FILE",
                        help="data file to write (gzipped if it ends with .gz)")
    common.add_argument("--radius", type=float, help="cell radius R [um] (36)")
    common.add_argument("--thickness", type=float, help="wall thickness [um] (320)")
    common.add_argument("--length", type=float, help="axial length [um]")
    common.add_argument("--pad", type=float,
                        help="box padding per side as a fraction of the extent (0.5)")
    common.add_argument("--max-cells", type=int, dest="max_cells",
                        help=f"refuse a larger sample ({lat.MAX_CELLS}; about "
                             f"{lat.BYTES_PER_CELL} bytes of memory per cell while building)")
    common.add_argument("--outer-bond-type", type=int, dest="outer_bond_type", metavar="N",
                        help="bond type N >= 2 for the bonds within the outermost layer (largest "
                             "z or radius: the adventitial side); default all bonds type 1")
    bent = argparse.ArgumentParser(add_help=False)
    bent.add_argument("--inner-radius", type=float, help="lumen radius [um] (1400)")
    bent.add_argument("--tol", type=float, help="relative bond tolerance (0.03; with "
                      "--equal-counts: largest in-row stretch + 0.01)")
    bent.add_argument("--equal-counts", action="store_true", default=None,
                      help="same number of cells per row in every layer (bent slab)")

    parser = argparse.ArgumentParser(prog="tunica-lattice", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="geometry", required=True, metavar="strip|ring|tube")
    strip = sub.add_parser("strip", parents=[common], help="flat strip (length 7210 um)")
    strip.add_argument("--width", type=float, help="circumferential width [um] (2810)")
    strip.add_argument("--periodic", choices=("x", "y"), default=None,
                       help="periodic along this axis (the representative sample)")
    ring = sub.add_parser("ring", parents=[common, bent], help="ring or segment (length 320 um)")
    ring.add_argument("--angle", type=float, help="angular extent [deg] (360)")
    ring.add_argument("--no-cut", dest="cut", action="store_false", default=None,
                      help="closed full ring instead of an axial cut at angle 0")
    sub.add_parser("tube", parents=[common, bent], help="closed tube (length 3000 um)")
    return parser


BUILDERS = {"strip": lat.hcp_strip, "ring": lat.ring, "tube": lat.tube}


def main(argv: list[str] | None = None) -> int:
    """Run ``tunica-lattice``; returns the exit status (0, or 2 on bad input)."""
    args = vars(_parser().parse_args(argv))
    geometry, output = args.pop("geometry"), args.pop("output")
    kwargs = {k: v for k, v in args.items() if v is not None}
    try:
        lattice = BUILDERS[geometry](**kwargs)
        formats.write_data(lattice, output)
    except (ValueError, TypeError, OSError, OverflowError, MemoryError) as err:
        print(f"ERROR: {err}", file=sys.stderr)
        return 2
    print(f"{lat.summary(lattice)} -> {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
