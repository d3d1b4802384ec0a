#!/usr/bin/python3
"""Inflation against scipy's exact Euclidean transform, side by side in one process.

For each map: gridnav.inflate(grid, r) (the integer two-phase transform, no roots, no nearest
cells), the full gridnav.DistanceField thresholded at r (what inflate computed before), and
scipy.ndimage.distance_transform_edt thresholded at r. Each is run ROUNDS times interleaved;
the fastest round of each is printed with the ratios. The three answers are checked equal.

usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/inflate_vs_scipy.py [ROUNDS]
(the shared Moving AI data at ../shared/data, relative to the checkout, for the 1024 map)
"""
import os
import sys
import time

import numpy as np
from scipy import ndimage

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NEW_YORK = os.path.join(ROOT, "..", "shared", "data", "movingai", "street", "NewYork_0_1024.map")


def maps():
    out = []
    if os.path.exists(NEW_YORK):
        out.append(("NewYork_0_1024 (1024 x 1024)", gridnav.load_map(NEW_YORK).grid.to_numpy() > 0))
    rng = np.random.default_rng(1)
    out.append(("random 10% (1024 x 1024)", rng.random((1024, 1024)) < 0.10))
    out.append(("random 1% (4096 x 4096)", rng.random((4096, 4096)) < 0.01))
    return out


def timed(fn, rounds_log):
    t0 = time.perf_counter()
    result = fn()
    rounds_log.append(time.perf_counter() - t0)
    return result


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    radius = 4.5  # [cells] e.g. a 0.225 m robot on a 5 cm map
    print(f"inflate by {radius} cells, {rounds} interleaved rounds, fastest round each [ms]")
    print("| map | gridnav.inflate | DistanceField <= r | scipy edt <= r | inflate / scipy |")
    print("|---|---|---|---|---|")
    for name, blocked in maps():
        grid = gridnav.Grid.from_numpy(blocked)
        times = {"inflate": [], "field": [], "scipy": []}
        for _ in range(rounds):
            a = timed(lambda: gridnav.inflate(grid, radius).to_numpy() > 0, times["inflate"])
            b = timed(lambda: gridnav.DistanceField(grid).to_numpy() <= radius + 1e-9, times["field"])
            c = timed(lambda: ndimage.distance_transform_edt(~blocked) <= radius + 1e-9, times["scipy"])
        if not (np.array_equal(a, b) and np.array_equal(a, c)):
            sys.exit(f"{name}: the three inflations differ")
        best = {k: 1000 * min(v) for k, v in times.items()}
        print(f"| {name} | {best['inflate']:.1f} | {best['field']:.1f} | {best['scipy']:.1f} | "
              f"{best['inflate'] / best['scipy']:.2f} |")


if __name__ == "__main__":
    main()
