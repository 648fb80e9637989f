#!/usr/bin/env python3
"""Makes the example scans from sewing patterns: each panel of a
specification.json meshed flat and placed where the pattern puts it in 3D
(not draped). Run from this folder: python3 make_flat_examples.py"""
import json, math, os, random

sub = lambda a, b: tuple(x - y for x, y in zip(a, b))
cross = lambda a, b: (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

def rot(deg):
    x, y, z = (math.radians(a) for a in deg)
    cx, sx, cy, sy, cz, sz = math.cos(x), math.sin(x), math.cos(y), math.sin(y), math.cos(z), math.sin(z)
    rx = [[1, 0, 0], [0, cx, -sx], [0, sx, cx]]
    ry = [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]
    rz = [[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]]
    mul = lambda a, b: [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(rz, mul(ry, rx))  # R = Rz * Ry * Rx

def boundary(panel, per_edge=12):
    pts = []
    for e in panel["edges"]:
        s, t = (panel["vertices"][i] for i in e["endpoints"])
        d = (t[0] - s[0], t[1] - s[1])
        cx, cy = e.get("curvature", [0.5, 0.0])
        c = (s[0] + cx * d[0] - cy * d[1], s[1] + cx * d[1] + cy * d[0])
        for k in range(per_edge):
            u = k / per_edge
            pts.append(tuple((1 - u) ** 2 * s[i] + 2 * u * (1 - u) * c[i] + u * u * t[i] for i in range(2)))
    return pts

def mesh(spec, rings=6):
    verts, faces, labels = [], [], []
    for name, panel in spec["pattern"]["panels"].items():
        R, T = rot(panel["rotation"]), panel["translation"]
        ring = boundary(panel)
        cen = tuple(sum(p[i] for p in ring) / len(ring) for i in range(2))
        base = len(verts)
        # Concentric rings from the boundary towards the centre keep triangles well shaped.
        for r in range(rings):
            f = 1 - r / rings
            for p in ring:
                q = (cen[0] + f * (p[0] - cen[0]), cen[1] + f * (p[1] - cen[1]), 0.0)
                verts.append(tuple(sum(R[i][k] * q[k] for k in range(3)) + T[i] for i in range(3)))
                labels.append(name)
        q = (cen[0], cen[1], 0.0)
        verts.append(tuple(sum(R[i][k] * q[k] for k in range(3)) + T[i] for i in range(3)))
        labels.append(name)
        n, centre = len(ring), len(verts) - 1
        for r in range(rings - 1):
            for k in range(n):
                a, b = base + r * n + k, base + r * n + (k + 1) % n
                c, d = a + n, b + n
                faces += [(a, b, d), (a, d, c)]
        last = base + (rings - 1) * n
        faces += [(last + k, last + (k + 1) % n, centre) for k in range(n)]
    return verts, faces, labels

for sample in ["skirt_2_panels"]:
    spec = json.load(open(os.path.join(sample, "specification.json")))
    verts, faces, labels = mesh(spec)
    with open(os.path.join(sample, sample + "_sim.obj"), "w") as f:
        for v in verts: f.write("v %.4f %.4f %.4f\n" % v)
        for t in faces: f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
    with open(os.path.join(sample, sample + "_sim_segmentation.txt"), "w") as f:
        f.write("\n".join(labels) + "\n")
    # The same surface as a bare point cloud (cm) of 6000 random points, as a scanner might export it.
    rng = random.Random(1)
    area = lambda t: 0.5 * math.sqrt(sum(x * x for x in cross(sub(verts[t[1]], verts[t[0]]), sub(verts[t[2]], verts[t[0]]))))
    weights = [area(t) for t in faces]
    with open(sample + "_scan_points.xyz", "w") as f:
        for t in rng.choices(faces, weights=weights, k=6000):
            u, v = rng.random(), rng.random()
            if u + v > 1: u, v = 1 - u, 1 - v
            a, b, c = (verts[i] for i in t)
            f.write("%.4f %.4f %.4f\n" % tuple(a[i] + u * (b[i] - a[i]) + v * (c[i] - a[i]) for i in range(3)))
