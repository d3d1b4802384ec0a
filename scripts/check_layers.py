#!/usr/bin/python3
"""The house's layering rule: which gridnav library may include (and link) which.

Reads every source and header under src/<lib>/ and include/gridnav/<lib>/ of a checkout, and the
gridnav_* links of each library in its CMakeLists.txt, and reports each include or link of a
library that <lib> may not use. Exit 0 when there is none, 1 otherwise (each one on stderr).

    /usr/bin/python3 scripts/check_layers.py [ROOT]
"""
import pathlib
import re
import sys

# Each library and what it may use (directly); the flow is map -> plan -> smooth -> control ->
# sim -> report, with io (file formats) on core alone and config (parameter files) above sim.
ALLOWED = {
    "core": set(),
    "plan": {"core"},
    "smooth": {"core"},
    "control": {"core"},
    "sim": {"core", "plan", "smooth", "control"},
    "io": {"core"},
    "config": {"core", "io", "plan", "smooth", "control", "sim"},
    "report": {"core", "io", "config", "plan", "smooth", "control", "sim"},
    # gridnav_render (src/report/render.cpp, Cairo) is a library of its own: pictures need it,
    # summaries do not.
    "render": {"core", "io", "config", "plan", "smooth", "control", "sim", "report"},
    # experiments: the suites' worlds, robots and scores, above the simulator.
    "experiments": {"core", "io", "config", "plan", "smooth", "control", "sim", "report"},
    # paper: the paper's report, made of the experiments' measurements and the pictures.
    "paper": {"core", "io", "config", "plan", "smooth", "control", "sim", "report", "render", "experiments"},
}

# External libraries a library must not link: summaries and traces need no Cairo.
FORBIDDEN_LINKS = {"report": ["CAIRO", "cairo"]}

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]gridnav/([a-z_]+)/')
RELATIVE = re.compile(r'^\s*#\s*include\s*"\.\./([a-z_]+)/')
LINK = re.compile(r"target_link_libraries\(\s*gridnav_([a-z_]+)\b([^)]*)\)", re.S)


def include_violations(root):
    out = []
    for lib in ALLOWED:
        for base in (root / "src" / lib, root / "include" / "gridnav" / lib):
            if not base.is_dir():
                continue
            for f in sorted(base.rglob("*")):
                if f.suffix not in (".cpp", ".hpp", ".h", ".inc", ".in") or not f.is_file():
                    continue
                for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
                    m = INCLUDE.match(line) or RELATIVE.match(line)
                    if not m:
                        continue
                    used = m.group(1)
                    if used != lib and used in ALLOWED and used not in ALLOWED[lib]:
                        out.append(f"{f.relative_to(root)}:{n}: {lib} includes {used} "
                                   f"(may use: {', '.join(sorted(ALLOWED[lib])) or 'nothing'})")
    return out


def link_violations(root):
    out = []
    cmake = root / "CMakeLists.txt"
    if not cmake.is_file():
        return out
    text = cmake.read_text()
    for m in LINK.finditer(text):
        lib = m.group(1)
        if lib not in ALLOWED:
            continue
        line = text.count("\n", 0, m.start()) + 1
        for bad in FORBIDDEN_LINKS.get(lib, []):
            if bad in m.group(2):
                out.append(f"CMakeLists.txt:{line}: gridnav_{lib} links {bad} (it must not)")
        for used in re.findall(r"\bgridnav_([a-z_]+)\b", m.group(2)):
            if used in ALLOWED and used != lib and used not in ALLOWED[lib]:
                out.append(f"CMakeLists.txt:{line}: gridnav_{lib} links gridnav_{used} "
                           f"(may use: {', '.join(sorted(ALLOWED[lib])) or 'nothing'})")
    return out


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = include_violations(root) + link_violations(root)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"{len(problems)} layering violation(s); the rule is in scripts/check_layers.py", file=sys.stderr)
        return 1
    print("layers: every include and link follows the rule")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
