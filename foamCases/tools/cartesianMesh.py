#!/usr/bin/env python3
"""Axis-aligned (Cartesian) staircase mesh of a scene, from its body-fitted blockMeshDict.

    cartesianMesh.py BLOCKMESHDICT OUT_BLOCKMESHDICT OUT_TOPOSETDICT

Reads a blockMeshDict written by `wcmps geometry ... --blockmesh` (the shared geometry
module): its vertices (extent, one-cell thickness = cell size h) and the polyLine edges of
the `bed` patch (the bed curve). Writes

  OUT_BLOCKMESHDICT  one rectangular block over the same extent, square cells of size h,
                     one cell (h) thick, patches inlet, outlet, bed (bottom), atmosphere,
                     frontAndBack (empty);
  OUT_TOPOSETDICT    cellSet 'solid' = the cells of each column whose centre lies below the
                     bed curve at the column centre (one box per column), and cellSet
                     'fluid' = the rest.

`subsetMesh fluid -patch bed -overwrite` then removes the solid; its exposed faces join the
bed patch, a staircase of horizontal and vertical faces.

Why: Debian's OpenFOAM v1912 (1912.200626-1+b1) computes fvc::reconstruct wrongly on any
cell whose faces are not aligned with the axes (see foamCases/README.md, "The installed
OpenFOAM"); interFoam's cell velocity comes from fvc::reconstruct, so on the body-fitted
mesh it blows up within a few steps. On axis-aligned cells the result is exact.
"""
import re
import sys


def parse(path):
    text = open(path).read()
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"\bvertices\s*\((.*?)\n\);", text, re.S)
    verts = [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", m.group(1))]
    m = re.search(r"\bedges\s*\((.*?)\n\);", text, re.S)
    edges = {}
    if m:
        for a, b, pts in re.findall(r"polyLine\s+(\d+)\s+(\d+)\s*\(((?:\s*\([^()]*\))*)\s*\)", m.group(1)):
            edges[(int(a), int(b))] = [tuple(map(float, p.split())) for p in re.findall(r"\(([^()]*)\)", pts)]
    m = re.search(r"\bbed\s*\{[^{}]*?faces\s*\((.*?)\);\s*\}", text, re.S)
    faces = [tuple(map(int, f.split())) for f in re.findall(r"\(([^()]*)\)", m.group(1))]
    return verts, edges, faces


def bedCurve(verts, edges, faces):
    """The bed as a polyline from upstream to downstream (front plane, z = zmin)."""
    zmin = min(v[2] for v in verts)
    segs = []
    for f in faces:
        front = [i for i in f if abs(verts[i][2] - zmin) < 1e-12]
        if len(front) != 2:
            continue
        a, b = front
        if (a, b) in edges:
            pts = [verts[a][:2]] + [p[:2] for p in edges[(a, b)]] + [verts[b][:2]]
        elif (b, a) in edges:
            pts = [verts[b][:2]] + [p[:2] for p in edges[(b, a)]] + [verts[a][:2]]
        else:
            pts = [verts[a][:2], verts[b][:2]]
        if pts[0][0] > pts[-1][0]:
            pts.reverse()
        segs.append(pts)
    segs.sort(key=lambda s: (s[0][0], s[-1][0]))
    return [p for s in segs for p in s]   # repeated joints are zero-length pieces


def bedAt(curve, x):
    """Bed elevation at x (the highest, where the curve has a vertical piece at x)."""
    best = None
    for (x0, y0), (x1, y1) in zip(curve, curve[1:]):
        if x1 - x0 > 1e-12 and x0 - 1e-12 <= x <= x1 + 1e-12:
            y = y0 + (y1 - y0) * (x - x0) / (x1 - x0)
            best = y if best is None else max(best, y)
    if best is None:
        raise SystemExit("cartesianMesh.py: x = %g is outside the bed curve" % x)
    return best


HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  =========                 |
  \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\\\    /   O peration     | Version:  v1912
    \\\\  /    A nd           | Website:  www.openfoam.com
     \\\\/     M anipulation  |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
// Written by foamCases/tools/cartesianMesh.py from %s (Allrun -meshType cartesian).
"""


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, outBlock, outTopo = sys.argv[1:]
    verts, edges, faces = parse(src)
    xs = [v[0] for v in verts]; ys = [v[1] for v in verts]; zs = [v[2] for v in verts]
    x0, x1, y0, y1, z0, z1 = min(xs), max(xs), min(ys), max(ys), min(zs), max(zs)
    h = z1 - z0
    nx = max(1, int(round((x1 - x0) / h)))
    ny = max(1, int(round((y1 - y0) / h)))
    curve = bedCurve(verts, edges, faces)

    with open(outBlock, "w") as f:
        f.write(HEADER % ("blockMeshDict", src))
        f.write("// Square cells of %.6g m (%d x %d), the bed cut out afterwards by topoSet + subsetMesh.\n" % (h, nx, ny))
        f.write("scale 1;\n\nvertices\n(\n")
        for z in (z0, z1):
            for (x, y) in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
                f.write("    (%.9f %.9f %.9f)\n" % (x, y, z))
        f.write(");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (%d %d 1) simpleGrading (1 1 1)\n);\n\n" % (nx, ny))
        f.write("edges\n(\n);\n\nboundary\n(\n")
        for name, typ, face in (("inlet", "patch", "(0 4 7 3)"), ("outlet", "patch", "(1 2 6 5)"),
                                ("bed", "wall", "(0 1 5 4)"), ("atmosphere", "patch", "(3 7 6 2)"),
                                ("frontAndBack", "empty", "(0 3 2 1)\n            (4 5 6 7)")):
            f.write("    %s\n    {\n        type %s;\n        faces\n        (\n            %s\n        );\n    }\n" % (name, typ, face))
        f.write(");\n\nmergePatchPairs\n(\n);\n")

    dx = (x1 - x0) / nx
    dy = (y1 - y0) / ny
    boxes = []
    removed = 0
    for i in range(nx):
        xc = x0 + (i + 0.5) * dx
        yb = bedAt(curve, xc)
        n = sum(1 for j in range(ny) if y0 + (j + 0.5) * dy < yb)
        if n:
            removed += n
            boxes.append("            (%.9f %.9f -1) (%.9f %.9f 1)" % (xc - 0.25 * dx, y0 - 1.0, xc + 0.25 * dx, yb))
    with open(outTopo, "w") as f:
        f.write(HEADER % ("topoSetDict", src))
        f.write("// %d of %d cells lie below the bed (cell centre below the bed at the column centre).\n" % (removed, nx * ny))
        f.write("actions\n(\n    {\n        name    solid;\n        type    cellSet;\n        action  new;\n")
        f.write("        source  boxToCell;\n        sourceInfo\n        {\n            boxes\n            (\n")
        f.write("\n".join(boxes) if boxes else "            (0 0 0) (0 0 0)")
        f.write("\n            );\n        }\n    }\n")
        f.write("    {\n        name    fluid;\n        type    cellSet;\n        action  new;\n")
        f.write("        source  cellToCell;\n        sourceInfo { set solid; }\n    }\n")
        f.write("    {\n        name    fluid;\n        type    cellSet;\n        action  invert;\n    }\n);\n")
    print("cartesianMesh.py: %d x %d cells of %.6g m, %d below the bed, %d in the fluid"
          % (nx, ny, h, removed, nx * ny - removed))


if __name__ == "__main__":
    main()
