#!/usr/bin/env python3
"""Writes the meshes and path files of the sample cells in scenes/ (run from the repo root).

The scene.yaml files are written by hand; this script only makes their geometry, so that it can
be regenerated and reviewed. Units: metres.
"""
import math
import os


def box(x0, x1, y0, y1, z0, z1):
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    f = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return v, f


def write_obj(path, comment, solids, polylines):
    """solids: list of (name, [(vertices, quads)]); polylines: list of (name, points, closed)."""
    lines = ["# " + c for c in comment]
    count = 0
    for name, parts in solids:
        lines.append("o " + name)
        for verts, quads in parts:
            for v in verts:
                lines.append("v %.4f %.4f %.4f" % v)
            for q in quads:
                lines.append("f " + " ".join(str(count + i + 1) for i in q))
            count += len(verts)
    for name, pts, closed in polylines:
        lines.append("o " + name)
        for p in pts:
            lines.append("v %.4f %.4f %.4f" % p)
        idx = [count + i + 1 for i in range(len(pts))]
        if closed:
            idx.append(idx[0])
        lines.append("l " + " ".join(map(str, idx)))
        count += len(pts)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_ascii_stl_triangles(path, name, verts, tris):
    out = ["solid " + name]
    for tri in tris:
        a, b, c = (verts[i] for i in tri)
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        s = math.sqrt(sum(x * x for x in n)) or 1.0
        out.append("  facet normal %.6f %.6f %.6f" % tuple(x / s for x in n))
        out.append("    outer loop")
        for p in (a, b, c):
            out.append("      vertex %.5f %.5f %.5f" % p)
        out.append("    endloop")
        out.append("  endfacet")
    out.append("endsolid " + name)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def write_ascii_stl(path, name, verts, quads):
    write_ascii_stl_triangles(path, name, verts,
                              [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))])


def frustum(r0, z0, r1, z1, n=24):
    """A closed frustum about z from radius r0 at z0 to r1 at z1: vertices and outward triangles."""
    v = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z)
         for r, z in ((r0, z0), (r1, z1)) for k in range(n)]
    v += [(0.0, 0.0, z0), (0.0, 0.0, z1)]
    t = []
    for k in range(n):
        a, b = k, (k + 1) % n
        t += [(a, b, n + b), (a, n + b, n + a)]  # side
        t += [(2 * n, b, a), (2 * n + 1, n + a, n + b)]  # bottom (-z), top (+z)
    return v, t


def weld_bracket(d):
    # Base plate 0.30 x 0.20 x 0.01 and an upright 0.30 x 0.012 x 0.15; P at the base's bottom
    # centre. Fillet seams on both sides of the upright (OBJ lines), a stitch seam round the
    # front half of the base plate, 19 mm clear of the upright (DXF LWPOLYLINE at elevation 0.01,
    # open) and a tack line (DXF LINE), a glue bead as CSV.
    seams = [(name, [(-0.14, y, 0.015), (0.0, y, 0.015), (0.14, y, 0.015)], False)
             for name, y in (("seam_front", -0.011), ("seam_back", 0.011))]
    write_obj(os.path.join(d, "part.obj"),
              ["Welding bracket: two plates and the fillet seams where they meet (OBJ 'l').",
               "Units: metres. Part frame P: bottom centre of the base plate."],
              [("bracket", [box(-0.15, 0.15, -0.10, 0.10, 0.0, 0.01),
                            box(-0.15, 0.15, -0.006, 0.006, 0.01, 0.16)])], seams)
    dxf = ["0", "SECTION", "2", "ENTITIES",
           "0", "LWPOLYLINE", "8", "stitch", "90", "4", "70", "0", "38", "0.01",
           "10", "-0.14", "20", "-0.025", "10", "-0.14", "20", "-0.09",
           "10", "0.14", "20", "-0.09", "10", "0.14", "20", "-0.025",
           "0", "LINE", "8", "tack", "10", "-0.14", "20", "0.0", "30", "0.16",
           "11", "0.14", "21", "0.0", "31", "0.16",
           "0", "ENDSEC", "0", "EOF"]
    with open(os.path.join(d, "seams.dxf"), "w") as f:
        f.write("\n".join(dxf) + "\n")
    rows = ["x,y,z"] + ["%.4f,%.4f,%.4f" % (-0.14 + 0.28 * k / 14, -0.08, 0.01 + 0.002 * math.sin(k))
                        for k in range(15)]
    # The MIG torch, in the flange frame F (z out of the flange): a neck tapering from 30 mm
    # radius at the flange to the 9 mm nozzle, whose tip stands 15 mm short of the TCP (the
    # wire's stick-out) at z = 0.35 m.
    write_ascii_stl_triangles(os.path.join(d, "torch.stl"), "torch", *frustum(0.03, 0.0, 0.009, 0.335))
    with open(os.path.join(d, "bead.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


def glue_panel(d):
    # A 0.80 x 0.50 x 0.02 panel (ASCII STL); the bead runs 30 mm inside its edge with rounded
    # corners, as one closed 3D POLYLINE in a DXF (flag 8 + 1).
    v, q = box(-0.40, 0.40, -0.25, 0.25, 0.0, 0.02)
    write_ascii_stl(os.path.join(d, "panel.stl"), "panel", v, q)
    pts = []
    hx, hy, rc = 0.37, 0.22, 0.05
    for cx, cy, a0 in ((hx - rc, hy - rc, 0), (-hx + rc, hy - rc, 90),
                       (-hx + rc, -hy + rc, 180), (hx - rc, -hy + rc, 270)):
        for k in range(7):
            a = math.radians(a0 + 90 * k / 6)
            pts.append((cx + rc * math.cos(a), cy + rc * math.sin(a), 0.02))
    dxf = ["0", "SECTION", "2", "ENTITIES", "0", "POLYLINE", "8", "bead", "66", "1", "70", "9",
           "10", "0", "20", "0", "30", "0"]
    for p in pts:
        dxf += ["0", "VERTEX", "8", "bead", "10", "%.5f" % p[0], "20", "%.5f" % p[1],
                "30", "%.5f" % p[2], "70", "32"]
    dxf += ["0", "SEQEND", "8", "bead", "0", "ENDSEC", "0", "EOF"]
    with open(os.path.join(d, "bead.dxf"), "w") as f:
        f.write("\n".join(dxf) + "\n")


def deburr_casting(d):
    # A pump-housing-like casting: a 0.36 x 0.24 x 0.18 block on a 0.44 x 0.32 x 0.03 flange.
    # Deburring runs along the block's top edges (OBJ lines, closed loop) and along the flange's
    # long edges (CSV).
    top = [(-0.18, -0.12, 0.21), (0.18, -0.12, 0.21), (0.18, 0.12, 0.21), (-0.18, 0.12, 0.21)]
    write_obj(os.path.join(d, "casting.obj"),
              ["Casting to deburr: block on a flange; the block's top edge loop (OBJ 'l').",
               "Units: metres. Part frame P: bottom centre of the flange."],
              [("casting", [box(-0.22, 0.22, -0.16, 0.16, 0.0, 0.03),
                            box(-0.18, 0.18, -0.12, 0.12, 0.03, 0.21)])],
              [("top_edge", top, True)])
    rows = ["x,y,z"] + ["%.4f,%.4f,%.4f" % (-0.21 + 0.42 * k / 20, -0.155, 0.03) for k in range(21)]
    with open(os.path.join(d, "flange_edge.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    for name, make in (("weld_bracket", weld_bracket), ("glue_panel", glue_panel),
                       ("deburr_casting", deburr_casting)):
        d = os.path.join("scenes", name)
        os.makedirs(d, exist_ok=True)
        make(d)
