#!/usr/bin/python3
"""Renders a perifrac frame (.vtu) as a PNG scatter plot coloured by a field.

usage: snapshot.py FRAME.vtu OUT.png [--field damage] [--title TEXT]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "output"))
from read_vtu_fields import read_vtu  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("frame")
    parser.add_argument("out")
    parser.add_argument("--field", default="damage")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    frame = read_vtu(args.frame)
    points = frame.points
    values = frame.fields[args.field]
    if values.ndim > 1:
        values = (values ** 2).sum(axis=1) ** 0.5
    fig, ax = plt.subplots(figsize=(8, 5))
    sc = ax.scatter(points[:, 0], points[:, 1], c=values, s=2, cmap="viridis")
    fig.colorbar(sc, ax=ax, label=args.field)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(args.title or os.path.basename(args.frame))
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
