#!/usr/bin/python3
"""Writes the paper's three maps and the classic trap maps (simple 30x30, standard 50x50, complex 50x50; 1 cell = 1 m).

The paper does not give its layouts; these are ours, drawn from its description (a sparse
simple map, a standard map of scattered blocks, a complex map of dense blocks and walls) and
from its dynamic runs: on the standard map the robot meets the horizontal mover (18,40)<->(10,40)
about 12 m after the start and the vertical mover (20,11)<->(20,29) about 30 m after it, and
the path is about 73 m long. Obstacles are rectangles [x0, y0, x1, y1] of cells, inclusive,
y up (row 0 at the bottom). The ASCII files are the data; this script documents them and
rewrites them: /usr/bin/python3 experiments/maps/make_paper_maps.py
"""
import os

MAPS = {
    "simple": {
        "size": (30, 30),
        "note": "simple, 30 x 30 cells of 1 m: a few blocks between the corners (2,2) and (27,27)",
        "rects": [
            (5, 5, 8, 11),
            (13, 2, 15, 8),
            (11, 14, 19, 16),
            (4, 19, 9, 21),
            (21, 19, 23, 26),
            (17, 23, 19, 27),
            (24, 9, 27, 11),
        ],
    },
    "standard": {
        "size": (50, 50),
        "note": "standard, 50 x 50 cells of 1 m: scattered blocks between (2,47) and (47,2)",
        "rects": [
            # upper left: the start's neighbourhood, open to the horizontal mover at y = 40
            (6, 44, 11, 46),
            (0, 36, 9, 40),
            (21, 44, 27, 47),
            (30, 40, 34, 47),
            (38, 43, 46, 45),
            # the left wall of the central corridor (x 17..22) where the vertical mover runs
            (9, 26, 15, 32),
            (4, 17, 12, 22),
            (11, 7, 16, 13),
            (2, 3, 7, 8),
            # the right side of the corridor
            (22, 27, 29, 38),
            (22, 15, 29, 26),
            (33, 26, 38, 35),
            (41, 29, 47, 33),
            (32, 17, 38, 21),
            (42, 16, 46, 24),
            # the lower right, towards the goal
            (21, 2, 26, 8),
            (30, 7, 36, 11),
            (39, 5, 42, 12),
        ],
    },
    "complex": {
        "size": (50, 50),
        "note": "complex, 50 x 50 cells of 1 m: a 6 x 6 lattice of 5 x 5 blocks, streets of 3 "
                "cells, walls closing streets into dead ends; between (1,1) and (47,47)",
        # The lattice: block (i, j) covers x 3+8i .. 7+8i, y 3+8j .. 7+8j.
        "lattice": {
            "skip": [(5, 5), (2, 3)],
            # the street closed between block (i, j) and (i+1, j) ("h") or (i, j+1) ("v")
            "walls": [("h", 0, 1), ("v", 1, 1), ("h", 1, 3), ("v", 2, 1), ("h", 3, 2),
                      ("v", 3, 3), ("v", 4, 0), ("h", 2, 4), ("v", 1, 4), ("h", 4, 4),
                      ("v", 0, 2), ("h", 3, 0), ("v", 4, 3), ("h", 1, 1), ("v", 2, 4)],
        },
        "rects": [(20, 28, 22, 30), (45, 40, 49, 41)],
    },
}

# Classic traps for a local planner (cells of 0.2 m; the scenarios set the resolution).
TRAPS = {
    "narrow_corridor": {
        "size": (100, 30),
        "note": "narrow corridor, 100 x 30 cells of 0.2 m: two rooms joined by a corridor "
                "1.2 m wide and 8 m long",
        "rects": [(30, 0, 69, 11), (30, 18, 69, 29)],
    },
    "doorway": {
        "size": (60, 60),
        "note": "doorway, 60 x 60 cells of 0.2 m: a wall across the room with a 1.0 m door "
                "near one end",
        "rects": [(0, 29, 44, 30), (50, 29, 59, 30)],
    },
    "open": {
        "size": (60, 40),
        "note": "open floor, 60 x 40 cells of 0.2 m, walls only at the edges of the map",
        "rects": [],
    },
}



def lattice_rects(spec):
    rects = []
    block = lambda i, j: (3 + 8 * i, 3 + 8 * j, 7 + 8 * i, 7 + 8 * j)
    for i in range(6):
        for j in range(6):
            if (i, j) not in spec["skip"]:
                rects.append(block(i, j))
    for kind, i, j in spec["walls"]:
        x0, y0, x1, y1 = block(i, j)
        rects.append((x1 + 1, y0, x1 + 3, y1) if kind == "h" else (x0, y1 + 1, x1, y1 + 3))
    return rects


def render(size, rects):
    w, h = size
    rows = [["."] * w for _ in range(h)]
    for x0, y0, x1, y1 in rects:
        assert 0 <= x0 <= x1 < w and 0 <= y0 <= y1 < h, (x0, y0, x1, y1)
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                rows[y][x] = "#"
    return ["".join(r) for r in reversed(rows)]  # top row (largest y) first


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, m in list(MAPS.items()) + list(TRAPS.items()):
        rects = m["rects"] + (lattice_rects(m["lattice"]) if "lattice" in m else [])
        lines = render(m["size"], rects)
        with open(os.path.join(here, name + ".txt"), "w") as f:
            f.write("; " + m["note"] + "\n")
            f.write("; written by make_paper_maps.py; rows top (y = %d) to bottom (y = 0)\n"
                    % (m["size"][1] - 1))
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
