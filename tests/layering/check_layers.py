#!/usr/bin/env python3
"""Checks derive's layering from the `#include "…"` lines of derive/src and derive/cli.

Each folder of derive/src is a layer; a file may include its own layer and the layers below it,
never one above it or a sibling. Within a layer, the components (a .hpp and its .cpp together)
must not include each other in a cycle. Every violation is printed as file:line: message, and the
exit status is 1 when there is any.

    check_layers.py [ROOT]    ROOT: the project's source folder (default: this file's ../..)
"""
import os
import re
import sys
from pathlib import Path

# Bottom to top. A layer may include any layer listed before it, except those in the same rank
# (siblings: report and codegen both build on checks, and neither needs the other).
RANKS = [
    ["base"],
    ["symbolic"],
    ["model"],
    ["io"],
    ["mechanics"],
    ["recursive"],
    ["checks"],
    ["report", "codegen"],
    ["cli"],
]
RANK = {layer: i for i, group in enumerate(RANKS) for layer in group}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(rel):
    """The layer of a path relative to derive/ ("src/model/model.hpp" → "model")."""
    parts = Path(rel).parts
    if parts[0] == "cli":
        return "cli"
    if parts[0] == "src" and len(parts) >= 3:
        return parts[1]
    return None


def target_of(include, including_layer):
    """The derive/-relative path an include names, or None for includes outside derive."""
    parts = Path(include).parts
    if parts and parts[0] in RANK and parts[0] != "cli":
        return str(Path("src", include))
    if parts and parts[0] == "cli":
        return include
    return None


def component(rel):
    return str(Path(rel).with_suffix(""))


def check(root):
    derive = Path(root) / "derive"
    problems = []
    edges = {}  # component -> {component: (file, line)}
    files = sorted(p for d in ("src", "cli") for p in (derive / d).rglob("*") if p.suffix in (".hpp", ".cpp"))
    if not files:
        return [f"{derive}: no sources found"]
    for path in files:
        rel = str(path.relative_to(derive))
        layer = layer_of(rel)
        if layer is None or layer not in RANK:
            problems.append(f"derive/{rel}:1: not in a layer folder (the layers are {', '.join(RANK)})")
            continue
        for number, text in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            m = INCLUDE.match(text)
            if not m:
                continue
            target = target_of(m.group(1), layer)
            if target is None:
                continue
            to_layer = layer_of(target)
            where = f"derive/{rel}:{number}"
            if not (derive / target).exists():
                problems.append(f'{where}: includes "{m.group(1)}", which does not exist')
                continue
            if RANK[to_layer] > RANK[layer]:
                problems.append(f'{where}: {layer} includes "{m.group(1)}" from {to_layer}, a layer above it')
            elif RANK[to_layer] == RANK[layer] and to_layer != layer:
                problems.append(f'{where}: {layer} includes "{m.group(1)}" from its sibling layer {to_layer}')
            a, b = component(rel), component(target)
            if a != b:
                edges.setdefault(a, {}).setdefault(b, where)
    problems += cycles(edges)
    return problems


def cycles(edges):
    """One message per cycle among components, naming each include that closes it."""
    found, state, stack = [], {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt, where in sorted(edges.get(node, {}).items()):
            if state.get(nxt) == "open":
                loop = stack[stack.index(nxt):] + [nxt]
                steps = ", ".join(f"{edges[x][y]}" for x, y in zip(loop, loop[1:]))
                found.append(f"{where}: closes the include cycle {' -> '.join(loop)} (includes at {steps})")
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(edges):
        if node not in state:
            visit(node)
    return found


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering problem(s)")
        return 1
    print("layering: every include goes down a layer or stays in its own, and no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
