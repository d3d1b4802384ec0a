#!/usr/bin/env python3
"""How long each file of the last build took to compile, slowest first, from ninja's log.

    scripts/build_times.py [BUILD_DIR] [N]      default build/release, the 20 slowest

A file built twice counts its last build; times are wall clock with the build's parallelism (the
test command builds with -j of the machine's cores)."""
import os
import sys


def main(argv):
    build = argv[1] if len(argv) > 1 else "build/release"
    count = int(argv[2]) if len(argv) > 2 else 20
    log = os.path.join(build, ".ninja_log")
    if not os.path.exists(log):
        sys.stderr.write(f"{log}: no ninja log (build with the CMake presets first)\n")
        return 2
    last = {}
    with open(log) as f:
        for line in f:
            fields = line.rstrip("\n").split("\t")
            if line.startswith("#") or len(fields) < 4 or not fields[3].endswith(".o"):
                continue
            last[fields[3]] = (int(fields[1]) - int(fields[0])) / 1000.0
    for target, seconds in sorted(last.items(), key=lambda kv: -kv[1])[:count]:
        print(f"{seconds:6.1f} s  {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
