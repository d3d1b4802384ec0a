#!/usr/bin/python3
"""No function longer than the limit in src/ and apps/ (issue 12: about 60 lines to read at once,
80 at most), with the ones kept longer on purpose named below with their reasons.

A function here is a definition at namespace level of a clang-formatted file: a line at column 0
that opens a body with "{" at the end of its signature, closed by the next line that is exactly
"}". Its length is the lines between the braces. (Functions defined inside a class body are not
measured: they are short accessors here.) Exit 0 when none is too long, 1 otherwise.

    /usr/bin/python3 scripts/check_function_size.py [ROOT] [--limit N]
"""
import pathlib
import re
import sys

LIMIT = 80

# Kept longer on purpose: "file:function" -> why.
KEPT = {
    "src/control/dwa_params.cpp:dwa_param_table":
        "the DWA's parameter table, one row a parameter: data read as a list, the one place each "
        "parameter's name, unit, range and help are written",
    "src/sim/navigator_params.cpp:navigator_param_table":
        "the navigator's parameter table, one row a parameter (as dwa_param_table)",
}

START = re.compile(r"^[A-Za-z_][^;]*$")          # column 0, not a statement
NAME = re.compile(r"([A-Za-z_][A-Za-z_0-9:~]*)\s*\(")
NOT_FUNCTION = ("namespace", "struct", "class", "enum", "union", "extern", "using", "typedef", "#",
                "template <", "static_assert")


def functions(path):
    """(name, first line, length) of each namespace-level function definition in the file."""
    lines = path.read_text(errors="replace").splitlines()
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if not START.match(line) or line.startswith(NOT_FUNCTION) or "(" not in line:
            i += 1
            continue
        # The signature runs to the line ending with "{" (at most 8 lines on).
        j = i
        while j < len(lines) and j < i + 8 and not lines[j].rstrip().endswith("{"):
            if lines[j].rstrip().endswith(";"):
                break
            j += 1
        if j >= len(lines) or not lines[j].rstrip().endswith("{") or lines[j].rstrip().endswith("= {"):
            i += 1
            continue
        k = j + 1
        while k < len(lines) and lines[k] != "}":
            if lines[k].startswith("}") or (lines[k] and not lines[k][0].isspace() and not lines[k].startswith("#")
                                            and lines[k].strip() != ""):
                break  # something else at column 0: not a function body of this shape
            k += 1
        if k < len(lines) and lines[k] == "}":
            m = NAME.search(line.split("(")[0] + "(")
            out.append((m.group(1).split("::")[-1] if m else "?", i + 1, k - j - 1))
            i = k + 1
        else:
            i += 1
    return out


def main(argv):
    root = pathlib.Path(".")
    limit = LIMIT
    args = list(argv[1:])
    if "--limit" in args:
        n = args.index("--limit")
        limit = int(args[n + 1])
        del args[n:n + 2]
    if args:
        root = pathlib.Path(args[0])
    too_long = []
    seen_kept = set()
    for base in ("src", "apps"):
        for f in sorted((root / base).rglob("*.cpp")):
            rel = f.relative_to(root).as_posix()
            for name, line, length in functions(f):
                if length <= limit:
                    continue
                key = f"{rel}:{name}"
                if key in KEPT:
                    seen_kept.add(key)
                    continue
                too_long.append(f"{rel}:{line}: {name} is {length} lines (at most {limit})")
    for key in sorted(set(KEPT) - seen_kept):
        too_long.append(f"{key}: kept as long on purpose but no longer is: drop it from KEPT")
    for t in too_long:
        sys.stderr.write(t + "\n")
    if not too_long:
        print(f"function size: every function in src/ and apps/ within {limit} lines "
              f"({len(KEPT)} tables kept longer on purpose)")
    return 1 if too_long else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
