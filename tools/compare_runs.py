#!/usr/bin/python3
"""Compare two trees of validation output (validation/NAME/check --out DIR) for a
behaviour-preserving change: every metrics.json value must be identical except timings,
and every frame (.vtu), series (.csv) and aperture file byte-identical.

    tools/compare_runs.py BEFORE_DIR AFTER_DIR [--ignore KEY ...]

Exit 0 when identical, 1 with a list of differences otherwise. Timing keys (wall time,
throughput, dates) and the version stamp in summary.json are ignored because they move
between identical runs.
"""
import argparse
import hashlib
import json
import pathlib
import sys

TIMING_WORDS = ("seconds", "runtime", "per_second", "wall", "elapsed", "date", "started", "finished",
                "_time_s", "throughput", "memory")


def is_timing(key: str) -> bool:
    return any(word in key for word in TIMING_WORDS)


def flatten(value, prefix=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from flatten(v, f"{prefix}[{i}]")
    else:
        yield prefix, value


def compare_json(a: pathlib.Path, b: pathlib.Path, ignore, out):
    fa = dict(flatten(json.loads(a.read_text())))
    fb = dict(flatten(json.loads(b.read_text())))
    for key in sorted(set(fa) | set(fb)):
        leaf = key.split(".")[-1]
        if is_timing(key) or leaf in ignore or any(key.startswith(i) for i in ignore):
            continue
        if key not in fa or key not in fb:
            out.append(f"{b}: key {key} only in {'after' if key in fb else 'before'}")
        elif fa[key] != fb[key]:
            out.append(f"{b}: {key}: {fa[key]!r} -> {fb[key]!r}")


def digest(path: pathlib.Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("before", type=pathlib.Path)
    parser.add_argument("after", type=pathlib.Path)
    parser.add_argument("--ignore", nargs="*", default=[], help="metric keys to skip")
    args = parser.parse_args()
    differences = []
    compared = 0
    for before in sorted(args.before.rglob("*")):
        if not before.is_file():
            continue
        rel = before.relative_to(args.before)
        after = args.after / rel
        if before.suffix not in (".json", ".vtu", ".csv", ".pvd", ".yaml"):
            continue
        if not after.exists():
            differences.append(f"missing after: {rel}")
            continue
        compared += 1
        if before.suffix == ".json":
            compare_json(before, after, set(args.ignore), differences)
        elif before.suffix == ".yaml":
            # The resolved case: identical apart from its header comments.
            strip = lambda p: [l for l in p.read_text().splitlines() if not l.startswith("#")]
            if strip(before) != strip(after):
                differences.append(f"differs: {rel}")
        elif digest(before) != digest(after):
            differences.append(f"differs: {rel}")
    for line in differences:
        print(line)
    print(f"{compared} files compared, {len(differences)} differences")
    return 0 if not differences else 1


if __name__ == "__main__":
    sys.exit(main())
