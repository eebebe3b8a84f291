#!/usr/bin/python3
"""Writes obstacle.stl next to this script: the box of the MARIN dam break (Kleefsman et al.
2005) in the tutorial's axes, x along the tank, y up, z across: 0.161 m long, 0.161 m high
and 0.403 m wide, on the bed, its face towards the water at x = 0.8245 m, centred across
the 1 m wide tank. Twelve triangles, two per face, each listed counter-clockwise seen from
outside, so that the right-hand rule gives the outward normal written with it.

Usage
    constant/geometry/makeObstacle.py [-min X Y Z] [-max X Y Z]   # another box
"""

import argparse
import os

LOWER = (0.6635, 0.0, 0.2985)
UPPER = (0.8245, 0.161, 0.7015)


def faces(low, high):
    """(outward normal, four corners counter-clockwise seen from outside) of each face."""
    x0, y0, z0 = low
    x1, y1, z1 = high
    return [
        ((-1, 0, 0), [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)]),
        ((1, 0, 0), [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)]),
        ((0, -1, 0), [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)]),
        ((0, 1, 0), [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)]),
        ((0, 0, -1), [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)]),
        ((0, 0, 1), [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]),
    ]


def stl(low, high):
    lines = ["solid obstacle"]
    for normal, (a, b, c, d) in faces(low, high):
        for triangle in ((a, b, c), (a, c, d)):
            lines.append("  facet normal %g %g %g" % normal)
            lines.append("    outer loop")
            lines += ["      vertex %.9g %.9g %.9g" % corner for corner in triangle]
            lines.append("    endloop")
            lines.append("  endfacet")
    lines.append("endsolid obstacle")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-min", nargs=3, type=float, default=LOWER, metavar=("X", "Y", "Z"))
    parser.add_argument("-max", nargs=3, type=float, default=UPPER, metavar=("X", "Y", "Z"))
    options = parser.parse_args()
    if not all(low < high for low, high in zip(options.min, options.max)):
        parser.error("-min must be below -max in x, y and z")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "obstacle.stl")
    with open(path, "w") as stream:
        stream.write(stl(options.min, options.max))
    print("wrote", path)


if __name__ == "__main__":
    main()
