#!/usr/bin/env python3
"""The layering check must fail where it should: on a copy of derive/src and derive/cli it passes
as is, then fails on each planted fault, naming the file and line of the planted include.

    test_check_layers.py ROOT    ROOT: the project's source folder
"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

CHECKER = Path(__file__).with_name("check_layers.py")


def run(root):
    r = subprocess.run([sys.executable, str(CHECKER), str(root)], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def plant(root, rel, line):
    """Appends an include to derive/<rel>; returns its line number."""
    path = root / "derive" / rel
    lines = path.read_text(encoding="utf-8").splitlines()
    lines.append(line)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return len(lines)


def main():
    source = Path(sys.argv[1])
    failures = []
    # Each case: what to plant (file, include) and what the message must contain.
    cases = [
        ("upward include", [("src/model/model.hpp", '#include "codegen/codegen.hpp"')],
         "model includes \"codegen/codegen.hpp\" from codegen, a layer above it"),
        ("sibling include", [("src/report/equations_report.cpp", '#include "codegen/codegen.hpp"')],
         "from its sibling layer codegen"),
        ("cycle in a layer", [("src/base/json.hpp", '#include "base/diagnostics.hpp"'),
                              ("src/base/diagnostics.cpp", '#include "base/json.hpp"')],
         "closes the include cycle"),
        ("file outside the layers", None, "not in a layer folder"),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        clean = Path(tmp) / "clean"
        for d in ("src", "cli"):
            shutil.copytree(source / "derive" / d, clean / "derive" / d)
        status, out = run(clean)
        if status != 0:
            failures.append(f"the unmodified copy fails the check:\n{out}")
        for i, (name, plants, expected) in enumerate(cases):
            root = Path(tmp) / f"case{i}"
            shutil.copytree(clean, root)
            where = []
            if plants is None:
                (root / "derive" / "src" / "stray.cpp").write_text("int stray;\n", encoding="utf-8")
                where.append("derive/src/stray.cpp:1")
            else:
                for rel, line in plants:
                    where.append(f"derive/{rel}:{plant(root, rel, line)}")
            status, out = run(root)
            if status == 0:
                failures.append(f"{name}: the check passed")
            elif expected not in out:
                failures.append(f"{name}: the message lacks '{expected}':\n{out}")
            elif not any(w in out for w in where):
                failures.append(f"{name}: the message names none of {where}:\n{out}")
            else:
                print(f"{name}: caught: {out.splitlines()[0]}")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
