#!/usr/bin/env python3
"""Checks the module rules of docs/architecture.md (a ctest test).

- A module includes only its own headers and those of the modules it may use.
- No transport or file-format type (JSON, YAML, sockets) appears in the public headers of
  the algorithm modules.
"""
import pathlib
import re
import sys

# module -> the modules it may use (docs/architecture.md, "Modules").
ALLOWED = {
    "core": set(),
    "io": {"core"},
    "map": {"core", "io"},
    "render": {"core", "map"},
    "viewpoint": {"core", "io", "map"},
    "tether": {"core", "map"},
    "risk": {"core", "map", "tether"},
    "plan": {"core", "map", "risk", "tether", "viewpoint"},
    "vehicle": {"core"},
    "sim": {"core", "map", "tether", "vehicle"},
    "assist": {"core", "io", "map", "viewpoint", "tether", "risk", "plan", "vehicle"},
    "scenario": {"core", "io", "map", "render", "viewpoint", "tether", "risk", "plan", "vehicle",
                 "sim", "assist", "runtime"},
    # The live system: clock, control loop, planning worker, bus, recorder.
    "runtime": {"core", "io", "map", "tether", "vehicle", "assist"},
    # The composition root: what every front end (CLI, server, tests) wires the same way.
    "session": {"core", "io", "map", "render", "viewpoint", "tether", "risk", "plan", "vehicle",
                "sim", "assist", "scenario", "runtime"},
}
ALGORITHM_MODULES = {"core", "map", "viewpoint", "tether", "risk", "plan"}
TRANSPORT_HEADERS = re.compile(r"#include\s*[<\"](nlohmann/|yaml-cpp/|boost/asio|boost/beast|CLI/)")
TAVA_INCLUDE = re.compile(r"#include\s*\"tava/(\w+)/")


def main() -> int:
    root = pathlib.Path(__file__).resolve().parent.parent
    problems = []
    for top in ("include/tava", "src"):
        for path in sorted((root / top).glob("*/**/*")):
            if path.suffix not in (".hpp", ".cpp"):
                continue
            module = path.relative_to(root / top).parts[0]
            if module not in ALLOWED:
                problems.append(f"{path.relative_to(root)}: module '{module}' is not in the design")
                continue
            # Test support headers are part of the tests that include them.
            is_test = path.stem.endswith(("_test", "_test_support"))
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                used = TAVA_INCLUDE.search(line)
                # Tests may reach further down the table (a map test building a scenario map).
                if used and used.group(1) != module and used.group(1) not in ALLOWED[module] \
                        and not is_test:
                    problems.append(f"{path.relative_to(root)}:{number}: {module} may not "
                                    f"include {used.group(1)}")
                if top == "include/tava" and module in ALGORITHM_MODULES and \
                        TRANSPORT_HEADERS.search(line):
                    problems.append(f"{path.relative_to(root)}:{number}: transport type in the "
                                    f"public header of '{module}'")
    for problem in problems:
        print(problem)
    print(f"module rules: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
