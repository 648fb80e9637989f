#!/usr/bin/env python3
"""Writes the small scan fixtures under tests/data/ (run from this folder).
The files are committed; this script records how they were made."""
import math, struct, os

def tube(radius=20.0, height=40.0, around=16, up=8, y0=60.0):
    verts, faces = [], []
    for j in range(up + 1):
        for i in range(around):
            a = 2 * math.pi * i / around
            r = radius * (1 + 0.25 * (1 - j / up))  # flares towards the hem
            verts.append((r * math.cos(a), y0 + height * j / up, r * math.sin(a)))
    for j in range(up):
        for i in range(around):
            a, b = j * around + i, j * around + (i + 1) % around
            c, d = a + around, b + around
            faces += [(a, b, d), (a, d, c)]
    return verts, faces

def ply_ascii(path, verts, faces):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % len(verts))
        if faces:
            f.write("element face %d\nproperty list uchar int vertex_indices\n" % len(faces))
        f.write("end_header\n")
        for v in verts: f.write("%.4f %.4f %.4f\n" % v)
        for t in faces: f.write("3 %d %d %d\n" % t)

def ply_binary(path, verts, faces):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(verts), len(faces))).encode())
        for v in verts: f.write(struct.pack("<3f", *v))
        for t in faces: f.write(struct.pack("<B3i", 3, *t))

def stl_ascii(path, verts, faces):
    with open(path, "w") as f:
        f.write("solid tube\n")
        for t in faces:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for i in t: f.write("      vertex %.4f %.4f %.4f\n" % verts[i])
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid tube\n")

def stl_binary(path, verts, faces):
    with open(path, "wb") as f:
        f.write(b"solid tube, binary: a header that starts as ASCII STL does".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for t in faces:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in t: f.write(struct.pack("<3f", *verts[i]))
            f.write(struct.pack("<H", 0))

def obj(path, verts, faces):
    with open(path, "w") as f:
        for v in verts: f.write("v %.4f %.4f %.4f\n" % v)
        for t in faces: f.write("f %d %d %d\n" % tuple(i + 1 for i in t))

verts, faces = tube()
ply_ascii("scans/tube_mesh.ply", verts, faces)
obj("scans/skirt_sample/skirt_sample_sim.obj", verts, faces)
stl_ascii("stl/tube_mesh.stl", verts, faces)
stl_binary("stl/tube_mesh_binary.stl", verts, faces)
with open("scans/skirt_sample/skirt_sample_sim_segmentation.txt", "w") as f:
    for v in verts: f.write(("front" if v[2] >= 0 else "back") + "\n")
with open("scans/tube_points.xyz", "w") as f:
    for v in verts: f.write("%.4f %.4f %.4f\n" % v)
with open("scans/tube_points.pcd", "w") as f:
    f.write("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA ascii\n" % (len(verts), len(verts)))
    for v in verts: f.write("%.4f %.4f %.4f\n" % v)

# Bad inputs, one problem each.
open("bad/empty.ply", "w").close()
with open("bad/nan.xyz", "w") as f:
    f.write("1 2 3\n4 nan 6\n7 8 9\n")
ply_binary("bad/full_binary.ply", verts, faces)
data = open("bad/full_binary.ply", "rb").read()
open("bad/truncated.ply", "wb").write(data[: len(data) // 3])
os.remove("bad/full_binary.ply")
obj("bad/no_faces.obj", verts[:20], [])
with open("bad/unknown.fbx", "w") as f:
    f.write("; FBX 7.4.0 project file\n")
with open("bad/no_triangles.stl", "w") as f:
    f.write("solid x\nendsolid x\n")
stl_binary("bad/full_binary.stl", verts, faces)
data = open("bad/full_binary.stl", "rb").read()
open("bad/truncated.stl", "wb").write(data[: len(data) // 3])
os.remove("bad/full_binary.stl")
with open("bad/vertex_two_numbers.stl", "w") as f:
    f.write("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n")
