#!/usr/bin/python3
"""Writes cloth.ply: a 2 x 2 sheet draped over an invisible support, as a 48 x 48 grid with
uvs (0..1) and smooth normals. Deterministic; run from this folder: /usr/bin/python3 make_cloth.py"""
import math

N = 48
verts, uvs = [], []
for j in range(N + 1):
    for i in range(N + 1):
        u, v = i / N, j / N
        x, z = 2 * u - 1, 2 * v - 1
        r = math.hypot(x, z)
        # A dome in the middle, folds running outwards, the hem hanging down.
        y = 0.6 * math.exp(-3 * r * r) + 0.06 * math.sin(9 * math.atan2(z, x)) * min(1, r) - 0.35 * max(0, r - 0.6)
        verts.append((x, y, z))
        uvs.append((u, v))

def idx(i, j):
    return j * (N + 1) + i

faces = []
for j in range(N):
    for i in range(N):
        # Counter-clockwise seen from above (+y): normals point up.
        faces.append((idx(i, j), idx(i + 1, j + 1), idx(i + 1, j)))
        faces.append((idx(i, j), idx(i, j + 1), idx(i + 1, j + 1)))

normals = [[0.0, 0.0, 0.0] for _ in verts]
for a, b, c in faces:
    pa, pb, pc = verts[a], verts[b], verts[c]
    e1 = [pb[k] - pa[k] for k in range(3)]
    e2 = [pc[k] - pa[k] for k in range(3)]
    n = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
    for v in (a, b, c):
        for k in range(3):
            normals[v][k] += n[k]
with open("cloth.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\ncomment draped cloth for bendrt's svbrdf/btf scenes (make_cloth.py)\n")
    f.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % len(verts))
    f.write("property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n")
    f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces))
    for p, n, t in zip(verts, normals, uvs):
        l = math.sqrt(sum(c * c for c in n)) or 1
        f.write("%.5f %.5f %.5f %.5f %.5f %.5f %.5f %.5f\n" % (p + tuple(c / l for c in n) + t))
    for a, b, c in faces:
        f.write("3 %d %d %d\n" % (a, b, c))
