#!/usr/bin/env python3
"""A slice through a 3D ifem run's fluid output: the velocity in a coordinate plane, with
the solid's points in that plane drawn over it.

Usage: slice_figure.py FLUID.pvtu OUT.png [--solid SOLID.pvtu] [--normal z] [--at 0]
                       [--window XMIN XMAX YMIN YMAX] [--component N] [--title TEXT]

Reads the .vtu pieces a .pvtu names (or one .vtu) as deal.II writes them (inline binary
data, zlib-compressed, base64: one header of block sizes, then the compressed blocks),
takes the output points that lie in the plane (normal axis = --at, within 1e-6 of the
mesh's extent) and draws the velocity's magnitude (or its component --component) by
triangulating those points, with arrows on a subset. The solid's output points in the plane
are drawn as dots. Needs numpy and matplotlib (/usr/bin/python3 on the CI machine).
"""

import argparse
import base64
import os
import re
import sys
import xml.etree.ElementTree as ElementTree
import zlib

import numpy as np

TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32,
         "Int64": np.int64, "UInt8": np.uint8, "UInt32": np.uint32}


def decode(text, dtype):
    """One DataArray's inline binary text: base64(header) base64(compressed blocks)."""
    text = "".join(text.split())
    n_blocks = int(np.frombuffer(base64.b64decode(text[:8])[:4], dtype=np.uint32)[0])
    header_length = 4 * (3 + n_blocks)
    header_chars = 4 * ((header_length + 2) // 3)
    header = np.frombuffer(base64.b64decode(text[:header_chars]), dtype=np.uint32)
    sizes = header[3:3 + n_blocks]
    data = base64.b64decode(text[header_chars:])
    pieces, offset = [], 0
    for size in sizes:
        pieces.append(zlib.decompress(data[offset:offset + int(size)]))
        offset += int(size)
    return np.frombuffer(b"".join(pieces), dtype=dtype)


def read_vtu(path):
    root = ElementTree.parse(path).getroot()
    if root.get("compressor") != "vtkZLibDataCompressor":
        sys.exit(f"{path}: expected deal.II's zlib-compressed binary VTU")
    piece = root.find("UnstructuredGrid/Piece")
    points = None
    fields = {}
    for array in piece.iter("DataArray"):
        values = decode(array.text, TYPES[array.get("type")])
        components = int(array.get("NumberOfComponents", "1"))
        if components > 1:
            values = values.reshape(-1, components)
        name = array.get("Name")
        if name is None and points is None:
            points = values.astype(float)
        elif name is not None:
            fields[name] = values
    return points, fields


def read_series(path):
    """All pieces of a .pvtu (or one .vtu), concatenated."""
    if not path.endswith(".pvtu"):
        return read_vtu(path)
    folder = os.path.dirname(path)
    sources = re.findall(r'<Piece\s+Source="([^"]+)"', open(path).read())
    all_points, all_fields = [], {}
    for source in sources:
        points, fields = read_vtu(os.path.join(folder, source))
        all_points.append(points)
        for name, values in fields.items():
            all_fields.setdefault(name, []).append(values)
    return np.vstack(all_points), {n: np.concatenate(v) for n, v in all_fields.items()}


def in_plane(points, axis, at):
    extent = points.max(axis=0) - points.min(axis=0)
    return np.abs(points[:, axis] - at) <= 1e-6 * max(extent.max(), 1e-300)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fluid")
    parser.add_argument("out")
    parser.add_argument("--solid")
    parser.add_argument("--normal", default="z", choices="xyz")
    parser.add_argument("--at", type=float, default=0.)
    parser.add_argument("--window", type=float, nargs=4)
    parser.add_argument("--component", type=int)
    parser.add_argument("--title", default="")
    args = parser.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as tri

    axis = "xyz".index(args.normal)
    ia, ib = [a for a in range(3) if a != axis]
    points, fields = read_series(args.fluid)
    if "velocity" not in fields:
        sys.exit(f"{args.fluid}: no velocity field")
    mask = in_plane(points, axis, args.at)
    if mask.sum() < 3:
        sys.exit(f"no output points in the plane {args.normal} = {args.at}")
    # patches share their boundary points: keep each position once
    plane, keep = np.unique(np.round(points[mask][:, [ia, ib]], 12), axis=0, return_index=True)
    velocity = fields["velocity"][mask][keep].astype(float)
    if args.component is None:
        value, label = np.linalg.norm(velocity, axis=1), "|v|"
    else:
        value, label = velocity[:, args.component], f"v_{'xyz'[args.component]}"
    if args.window:
        x0, x1, y0, y1 = args.window
        inside = ((plane[:, 0] >= x0) & (plane[:, 0] <= x1) &
                  (plane[:, 1] >= y0) & (plane[:, 1] <= y1))
        plane, velocity, value = plane[inside], velocity[inside], value[inside]

    figure, axes = plt.subplots(figsize=(7, 6))
    triangulation = tri.Triangulation(plane[:, 0], plane[:, 1])
    contours = axes.tricontourf(triangulation, value, levels=30, cmap="viridis")
    figure.colorbar(contours, ax=axes, label=label)
    step = max(1, len(plane) // 600)
    axes.quiver(plane[::step, 0], plane[::step, 1], velocity[::step, ia], velocity[::step, ib],
                color="white", width=0.002)
    if args.solid:
        solid_points, _ = read_series(args.solid)
        current = solid_points  # ifem writes the solid in its current configuration
        solid_mask = in_plane(current, axis, args.at)
        axes.plot(current[solid_mask][:, ia], current[solid_mask][:, ib], ".", color="red",
                  markersize=2, label="solid (output points in the plane)")
        axes.legend(loc="upper right", fontsize=8)
    axes.set_aspect("equal")
    axes.set_xlabel("xyz"[ia])
    axes.set_ylabel("xyz"[ib])
    axes.set_title(args.title or f"{args.fluid}: {label} in the plane {args.normal} = {args.at}")
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    low, high = points.min(axis=0), points.max(axis=0)
    print("fluid output points: " + str(len(points)) + ", box " +
          ", ".join(f"{'xyz'[a]} {low[a]:.4g} ... {high[a]:.4g}" for a in range(3)) +
          f", max distance from the {'xyz'[ia]} axis "
          f"{np.hypot(points[:, ib], points[:, axis]).max():.4g}")
    print(f"{args.out}: {len(plane)} points in the plane, {label} from {value.min():.4g} to "
          f"{value.max():.4g}")


if __name__ == "__main__":
    main()
