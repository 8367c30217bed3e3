#!/usr/bin/env python3
"""Writes vehicles/models/meshes/car_body.obj: a saloon-car body shell, lofted from cross-sections.

The mesh is normalised: x in [-0.5, 0.5] (nose at +x), y in [-0.5, 0.5], z in [0, 1] (the
lowest point of the sills is z = 0.10, the roof z = 1). Each model scales it to its own size
with the URDF <mesh scale="LENGTH WIDTH HEIGHT"/> and places it with the visual's <origin>
(docs/file-formats.md, "Visuals"). Run it from the repository root; the output is committed.
No normals are written: assimp generates smooth ones when it loads the file.
"""
import math
import os

# Side profile: (x, roof/bonnet height, underside height) at stations from tail to nose.
PROFILE = [
    (-0.500, 0.40, 0.20), (-0.490, 0.50, 0.14), (-0.450, 0.56, 0.11), (-0.330, 0.58, 0.10),
    (-0.280, 0.66, 0.10), (-0.200, 0.94, 0.10), (-0.120, 1.00, 0.10), (0.080, 1.00, 0.10),
    (0.150, 0.93, 0.10), (0.300, 0.62, 0.10), (0.420, 0.56, 0.10), (0.470, 0.52, 0.12),
    (0.495, 0.44, 0.17), (0.500, 0.34, 0.24),
]
BELT = 0.60  # the waistline: the full width below it, the narrower glasshouse above


def interp(xs, ys, x):
    for i in range(1, len(xs)):
        if x <= xs[i]:
            t = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + t * (ys[i] - ys[i - 1])
    return ys[-1]


def section(x, top, bottom):
    """The right half (y <= 0) of a cross-section, bottom centre to roof centre."""
    # Plan view: the body rounds off at the nose and the tail.
    end = min(x + 0.5, 0.5 - x)
    w = 0.5 * (0.86 + 0.14 * math.sqrt(min(1.0, end / 0.08)))
    belt = min(BELT, top - 0.02)
    glass = top - belt  # height of the glasshouse (0 over the bonnet and the boot)
    g = min(1.0, glass / 0.3)
    pts = [(0.0, bottom), (-0.90 * w, bottom), (-w, bottom + 0.06), (-w, belt - 0.02),
           (-0.98 * w, belt), (-(0.98 - 0.16 * g) * w, belt + 0.6 * glass),
           (-(0.98 - 0.24 * g) * w, top - 0.03 * g), (-(0.98 - 0.42 * g) * w, top), (0.0, top)]
    return pts


def main():
    stations = []
    xs = [p[0] for p in PROFILE]
    n = 48
    for i in range(n + 1):
        # Denser near the ends, where the shape turns.
        x = -0.5 + 0.5 * (1 - math.cos(math.pi * i / n))
        stations.append((x, interp(xs, [p[1] for p in PROFILE], x),
                         interp(xs, [p[2] for p in PROFILE], x)))
    verts, faces = [], []
    rings = []
    for x, top, bottom in stations:
        half = section(x, top, bottom)
        ring_pts = half + [(-y, z) for (y, z) in reversed(half[1:-1])]  # closed loop
        ring = []
        for y, z in ring_pts:
            verts.append((x, y, z))
            ring.append(len(verts))
        rings.append(ring)
    m = len(rings[0])
    for a, b in zip(rings, rings[1:]):
        for k in range(m):
            k2 = (k + 1) % m
            faces.append((a[k], a[k2], b[k2]))
            faces.append((a[k], b[k2], b[k]))
    for ring, flip in ((rings[0], True), (rings[-1], False)):  # end caps, fans from the centre
        x = verts[ring[0] - 1][0]
        zc = sum(verts[i - 1][2] for i in ring) / m
        verts.append((x, 0.0, zc))
        c = len(verts)
        for k in range(m):
            f = (c, ring[(k + 1) % m], ring[k])
            faces.append(tuple(reversed(f)) if flip else f)
    out = os.path.join("vehicles", "models", "meshes", "car_body.obj")
    with open(out, "w") as f:
        f.write("# vsim car body shell, written by scripts/make_car_body.py (normalised: "
                "x, y in [-0.5, 0.5], z in [0, 1])\n")
        f.write("o car_body\n")
        for v in verts:
            f.write("v %.5f %.5f %.5f\n" % v)
        for t in faces:
            f.write("f %d %d %d\n" % t)
    print("written: %s (%d vertices, %d triangles)" % (out, len(verts), len(faces)))


if __name__ == "__main__":
    main()
