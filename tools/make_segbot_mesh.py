#!/usr/bin/python3
"""Writes models/meshes/segbot.obj (+ .mtl): a simple segbot-like robot for the renderer.

A dark base cylinder of the footprint radius, a red lidar puck at the front, a silver mast,
and a laptop-coloured top plate. Units are metres, z up, x forward, origin on the floor at
the base's centre. Run from the repository root: tools/make_segbot_mesh.py
"""
import math
import os

OUT = os.path.join("models", "meshes")
verts, faces = [], []  # faces: (material, [vertex indices, 1-based])


def add(v):
    verts.append(v)
    return len(verts)


def cylinder(cx, cy, z0, z1, r, n, mat):
    bottom = [add((cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n), z0)) for i in range(n)]
    top = [add((cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n), z1)) for i in range(n)]
    for i in range(n):
        j = (i + 1) % n
        faces.append((mat, [bottom[i], bottom[j], top[j], top[i]]))
    faces.append((mat, list(reversed(bottom))))
    faces.append((mat, top))


def box(x0, y0, z0, x1, y1, z1, mat):
    c = [add((x, y, z)) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    for q in ([0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]):
        faces.append((mat, [c[k] for k in q]))


cylinder(0, 0, 0.0, 0.30, 0.25, 40, "base")
cylinder(0.12, 0, 0.30, 0.38, 0.05, 20, "lidar")
box(-0.14, -0.03, 0.30, -0.08, 0.03, 0.95, "mast")
box(-0.16, -0.16, 0.95, 0.12, 0.16, 0.98, "laptop")

os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "segbot.mtl"), "w") as f:
    for name, rgb in (("base", (0.18, 0.18, 0.2)), ("lidar", (0.8, 0.15, 0.1)), ("mast", (0.75, 0.75, 0.78)),
                      ("laptop", (0.25, 0.3, 0.45))):
        f.write(f"newmtl {name}\nKd {rgb[0]} {rgb[1]} {rgb[2]}\nKa 0.1 0.1 0.1\n\n")
with open(os.path.join(OUT, "segbot.obj"), "w") as f:
    f.write("# A simple segbot-like robot, written by tools/make_segbot_mesh.py\nmtllib segbot.mtl\n")
    for v in verts:
        f.write("v %.4f %.4f %.4f\n" % v)
    current = None
    for mat, idx in faces:
        if mat != current:
            f.write(f"usemtl {mat}\n")
            current = mat
        f.write("f " + " ".join(str(i) for i in idx) + "\n")
print(f"{len(verts)} vertices, {len(faces)} faces")
