#!/usr/bin/env python3
"""The deterministic figures of `gridnav paper`'s CSV tables: every column that does not depend on
the clock (lengths, expanded nodes, outcomes, rates; not times). The CLI test compares a run's
with the pinned ones in tests/data/paper_figures.json, so a change that alters a figure the report
printed shows up as a failing test, not a silent drift.

    paper_figures.py OUT_DIR                 prints the figures of a run as JSON
    paper_figures.py OUT_DIR --pin FILE      writes them to FILE (after a change meant to alter them;
                                             the run must use the CLI test's arguments)
"""
import csv
import json
import os
import sys

# Per table, the columns that repeat run after run (no search or cycle times, no wall clock).
COLUMNS = {
    "table2.csv": ["map", "planner", "length_m", "length_ratio", "expanded", "generated", "fallback"],
    "table2_reductions.csv": ["map", "jps_expanded", "improved_expanded", "nodes_reduction_pct",
                              "paper_nodes_reduction_pct", "length_change_pct"],
    "movingai.csv": ["set", "planner", "queries", "optimal", "suboptimal", "failed", "invalid", "mean_ratio",
                     "max_ratio", "mean_expanded"],
    "dynamic_runs.csv": ["scenario", "dwa", "success", "collision", "steps", "points", "plan_length_m",
                         "driven_m", "time_s", "min_clearance_m", "replans"],
    "encounters.csv": ["scenario", "mover", "t_begin_s", "t_end_s", "min_distance_m", "v_before", "v_min",
                       "omega_peak", "slowed", "steered"],
    "phases.csv": ["scenario", "dwa", "phases", "success_rate", "success_lo", "success_hi", "collision_rate",
                   "collisions_moving", "collisions_hit", "timeout_rate", "paired"],
    "suites.csv": ["suite", "dwa", "cases", "success_rate", "collision_rate"],
    "weight_scale.csv": ["set", "k", "mean_ratio", "mean_expanded"],
}


def figures(out_dir):
    """{table: [[value, ...] per row]} for the tables of COLUMNS that the run wrote."""
    result = {}
    for table, columns in COLUMNS.items():
        path = os.path.join(out_dir, table)
        if not os.path.exists(path):
            continue
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        missing = [c for c in columns if rows and c not in rows[0]]
        if missing:
            raise ValueError(f"{path}: no column {missing}")
        result[table] = [[r[c] for c in columns] for r in rows]
    return result


def main(argv):
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--pin"):
        sys.stderr.write(__doc__)
        return 2
    got = figures(argv[1])
    text = json.dumps({"columns": COLUMNS, "tables": got}, indent=1) + "\n"
    if len(argv) == 4:
        with open(argv[3], "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
