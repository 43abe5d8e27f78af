#!/usr/bin/python3
"""Every #include "perifrac/FOLDER/..." in src/perifrac goes to the same folder or to one
listed above it in the layer list of docs/architecture.md (the code block under "Layers").

    tools/check_layers.py [SOURCE_ROOT]

Exit 0 when the layering holds, 1 with each offending include otherwise.
"""
import pathlib
import re
import sys


def layer_order(doc: str):
    block = doc.split("## Layers", 1)[1].split("```", 2)[1]
    return [m.group(1) for m in re.finditer(r"^([a-z_]+)/", block, re.M)]


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
    order = layer_order((root / "docs" / "architecture.md").read_text())
    rank = {name: k for k, name in enumerate(order)}
    src = root / "src" / "perifrac"
    bad = []
    folders = sorted(p.name for p in src.iterdir() if p.is_dir())
    for folder in folders:
        if folder not in rank:
            bad.append(f"src/perifrac/{folder}/ is not in the layer list of docs/architecture.md")
    for path in sorted(src.rglob("*.[ch]pp")):
        here = path.relative_to(src).parts[0]
        for line_no, line in enumerate(path.read_text().splitlines(), 1):
            m = re.match(r'\s*#include "perifrac/([a-z_]+)/', line)
            if not m or m.group(1) == here or here not in rank:
                continue
            there = m.group(1)
            if there not in rank or rank[there] > rank[here]:
                bad.append(f"{path.relative_to(root)}:{line_no}: {here}/ includes {there}/ (below it)")
    for line in bad:
        print(line)
    print(f"{len(order)} layers, {len(bad)} violations")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
