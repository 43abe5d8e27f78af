#!/usr/bin/python3
"""Read perifrac output with VTK into numpy (helper for checks and validation).

    from read_vtu_fields import read_pvd, read_vtu
    frames = read_pvd("out/plate.pvd")          # [(time, Path), ...] in file order
    frame = read_vtu(frames[-1][1])             # VtuFrame(points, cells, cell_types, fields)
    damage = frame.fields["damage"]             # shape (N,) or (N, 3)

Run as a script to print a summary of one .vtu or every frame of a .pvd:

    /usr/bin/python3 read_vtu_fields.py out/plate.pvd

Uses /usr/bin/python3 (the interpreter with vtk and numpy installed).
"""
from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class OutputFormatError(Exception):
    """The file exists but is not what perifrac is supposed to write."""


@dataclass
class VtuFrame:
    path: Path
    points: np.ndarray  # (N, 3) float64
    cells: int
    cell_types: np.ndarray  # (cells,) uint8
    fields: dict[str, np.ndarray] = field(default_factory=dict)
    integer_fields: set[str] = field(default_factory=set)


def read_pvd(pvd_path: str | Path) -> list[tuple[float, Path]]:
    """Frames listed in a ParaView collection, file paths resolved against the
    .pvd's directory (that is how ParaView resolves them)."""
    pvd_path = Path(pvd_path)
    try:
        root = ET.parse(pvd_path).getroot()
    except ET.ParseError as e:
        raise OutputFormatError(f"{pvd_path}: not well-formed XML: {e}") from e
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise OutputFormatError(f"{pvd_path}: root is not <VTKFile type=\"Collection\">")
    collection = root.find("Collection")
    if collection is None:
        raise OutputFormatError(f"{pvd_path}: no <Collection> element")
    frames = []
    for ds in collection.findall("DataSet"):
        ts, rel = ds.get("timestep"), ds.get("file")
        if ts is None or rel is None:
            raise OutputFormatError(f"{pvd_path}: DataSet without timestep or file: {ds.attrib}")
        try:
            t = float(ts)
        except ValueError as e:
            raise OutputFormatError(f"{pvd_path}: timestep {ts!r} is not a number") from e
        frames.append((t, pvd_path.parent / rel))
    return frames


def read_vtu(vtu_path: str | Path) -> VtuFrame:
    """Reads one frame with vtkXMLUnstructuredGridReader. VTK reports problems
    through its error events rather than exceptions, so they are collected and
    turned into an OutputFormatError here."""
    import vtk  # imported here so read_pvd works without VTK
    from vtk.util.numpy_support import vtk_to_numpy

    vtu_path = Path(vtu_path)
    if not vtu_path.is_file():
        raise OutputFormatError(f"{vtu_path}: no such file")
    # A distributed run's frame is a .pvtu joining one piece per rank (docs/parallel.md).
    reader = (vtk.vtkXMLPUnstructuredGridReader() if vtu_path.suffix == ".pvtu"
              else vtk.vtkXMLUnstructuredGridReader())
    errors: list[str] = []
    # The observer only learns that an error happened; VTK also prints the
    # message to stderr, which is where the detail shows up.
    reader.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
    if not reader.CanReadFile(str(vtu_path)):
        raise OutputFormatError(f"{vtu_path}: vtkXMLUnstructuredGridReader cannot read it")
    reader.SetFileName(str(vtu_path))
    reader.Update()
    if errors:
        raise OutputFormatError(f"{vtu_path}: VTK reported {len(errors)} error(s) while reading")
    grid = reader.GetOutput()
    n = grid.GetNumberOfPoints()
    pts = grid.GetPoints()
    points = vtk_to_numpy(pts.GetData()).reshape(n, 3) if pts is not None else np.zeros((0, 3))
    types = grid.GetCellTypesArray()
    cell_types = vtk_to_numpy(types) if types is not None else np.zeros(0, np.uint8)
    frame = VtuFrame(vtu_path, points, grid.GetNumberOfCells(), cell_types)
    pd = grid.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        arr = pd.GetArray(k)
        if arr is None:  # a non-numeric array; perifrac writes none
            continue
        values = vtk_to_numpy(arr)
        comps = arr.GetNumberOfComponents()
        frame.fields[arr.GetName()] = values.reshape(-1, comps) if comps > 1 else values.reshape(-1)
        if np.issubdtype(values.dtype, np.integer):
            frame.integer_fields.add(arr.GetName())
    return frame


def _summarise(frame: VtuFrame) -> None:
    print(f"{frame.path}: {len(frame.points)} points, {frame.cells} cells")
    for name, v in frame.fields.items():
        shape = "x".join(str(s) for s in v.shape)
        kind = "int" if name in frame.integer_fields else "float"
        rng = f"[{np.nanmin(v):.6g}, {np.nanmax(v):.6g}]" if v.size else "[]"
        print(f"  {name:<16} {kind:<5} {shape:<12} range {rng}")


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    target = Path(argv[1])
    try:
        if target.suffix == ".pvd":
            for t, vtu in read_pvd(target):
                print(f"t = {t!r}")
                _summarise(read_vtu(vtu))
        else:
            _summarise(read_vtu(target))
    except OutputFormatError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
