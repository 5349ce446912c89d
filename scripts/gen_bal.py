#!/usr/bin/env python3
"""Writes bundle-adjustment scenes in the BAL format (Agarwal et al., ECCV
2010), standard library only, fixed seeds: the truth, with pixels of noise
σ = 1 px, and a perturbed start (what is written). Three scenes in the
sizes of the public sets:

  around16   16 cameras on a ring around the points   (Dubrovnik-16: 22k points, 84k observations)
  along49    49 cameras along a street, looking aside (Ladybug-49: 7.8k points, 31.8k observations)
  around250  250 cameras on a ring                    (Trafalgar-257 size: 60k points, 230k observations)

Each point is seen by 2 to 20 of the cameras it is in front of (down
their −z) and within 600 px of the centre for (about 4 on average, as
in the public sets); the
cameras are Bundler's (f 400 to 800 px, k1 within ±0.1, k2 within
±0.01). The start: each camera but the first rotated by 0.01 rad about a
random axis and moved 0.05, f 1 % off, each point moved 0.05 (the scene
is 10 across).

Usage: gen_bal.py NAME OUT.txt   (NAME: around16, along49, around250)
"""
import math
import random
import sys

SCENES = {
    # name: (layout, cameras, points, seed, the mean of the observations
    # per point beyond 2 before the cut at 20 and at those that see it)
    "around16": ("around", 16, 22000, 16, 2.4),
    "along49": ("along", 49, 7800, 49, 2.9),
    "around250": ("around", 250, 60000, 250, 2.4),
}


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    n = math.sqrt(sum(v * v for v in a))
    return tuple(v / n for v in a)


def rotate(w, x):
    """R(ω)·x by Rodrigues' formula."""
    th = math.sqrt(sum(v * v for v in w))
    if th == 0.0:
        return tuple(x)
    a = tuple(v / th for v in w)
    c, s = math.cos(th), math.sin(th)
    d = sum(p * q for p, q in zip(a, x))
    ax = cross(a, x)
    return tuple(x[i] * c + ax[i] * s + a[i] * d * (1 - c) for i in range(3))


def angle_axis(rows):
    """ω of the rotation with rows `rows` (through the quaternion, robust at
    any angle)."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = rows
    t = m00 + m11 + m22
    if t > 0:
        s = 2.0 * math.sqrt(t + 1.0)
        w, x, y, z = 0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        w, x, y, z = (m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        w, x, y, z = (m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        w, x, y, z = (m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    v = math.sqrt(x * x + y * y + z * z)
    if v == 0.0:
        return (0.0, 0.0, 0.0)
    angle = 2.0 * math.atan2(v, w)
    return (angle * x / v, angle * y / v, angle * z / v)


def look_at(centre, target, rng):
    """A camera at `centre` looking at `target` down its −z: (ω, t, [f, k1, k2])."""
    z = normalize(tuple(c - t for c, t in zip(centre, target)))
    x = normalize(cross((0.0, 0.0, 1.0), z))
    y = cross(z, x)
    w = angle_axis((x, y, z))
    t = tuple(-v for v in rotate(w, centre))
    return [w, t, [rng.uniform(400, 800), rng.uniform(-0.1, 0.1), rng.uniform(-0.01, 0.01)]]


def project(cam, x):
    w, t, (f, k1, k2) = cam
    p = tuple(a + b for a, b in zip(rotate(w, x), t))
    if p[2] >= -0.1:
        return None
    q = (-p[0] / p[2], -p[1] / p[2])
    s = q[0] * q[0] + q[1] * q[1]
    g = f * (1 + k1 * s + k2 * s * s)
    u = (g * q[0], g * q[1])
    return u if abs(u[0]) < 600 and abs(u[1]) < 600 else None


def scene(layout, n_cameras, n_points, seed, extra):
    rng = random.Random(seed)
    cameras = []
    for k in range(n_cameras):
        if layout == "around":
            a = 2 * math.pi * k / n_cameras
            centre = (10 * math.cos(a), 10 * math.sin(a), rng.uniform(-1, 1))
            target = (rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0.0)
        else:
            s = 2.0 * k
            centre = (s, rng.uniform(-0.2, 0.2), 1.5 + rng.uniform(-0.1, 0.1))
            target = (s + rng.uniform(-1, 1), 8.0, 1.5)
        cameras.append(look_at(centre, target, rng))
    points, observations = [], []
    while len(points) < n_points:
        if layout == "around":
            x = (rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-2, 2))
            near = range(n_cameras)
        else:
            x = (rng.uniform(-5, 2.0 * n_cameras + 5), rng.uniform(6, 12), rng.uniform(0, 8))
            k0 = int(x[0] / 2.0)
            near = range(max(0, k0 - 12), min(n_cameras, k0 + 13))
        seen = [(k, u) for k in near if (u := project(cameras[k], x)) is not None]
        if len(seen) < 2:
            continue
        want = min(len(seen), 20, 2 + int(rng.expovariate(1 / extra)))
        j = len(points)
        points.append(x)
        for k, u in sorted(rng.sample(seen, want)):
            observations.append((k, j, u[0] + rng.gauss(0, 1), u[1] + rng.gauss(0, 1)))
    # The start.
    for k, cam in enumerate(cameras):
        if k == 0:
            continue
        axis = normalize((rng.gauss(0, 1), rng.gauss(0, 1), rng.gauss(0, 1)))
        # A small rotation composed on the left: ω ≈ ω + 0.01·axis (first order).
        cam[0] = tuple(w + 0.01 * a for w, a in zip(cam[0], axis))
        cam[1] = tuple(t + rng.gauss(0, 0.05 / math.sqrt(3)) for t in cam[1])
        cam[2][0] *= 1 + 0.01 * (1 if k % 2 else -1)
    points = [tuple(v + rng.gauss(0, 0.05 / math.sqrt(3)) for v in x) for x in points]
    return cameras, points, observations


def write(path, cameras, points, observations):
    with open(path, "w") as out:
        out.write(f"{len(cameras)} {len(points)} {len(observations)}\n")
        for k, j, u, v in observations:
            out.write(f"{k} {j} {u:.17g} {v:.17g}\n")
        for w, t, intr in cameras:
            for v in (*w, *t, *intr):
                out.write(f"{v:.17g}\n")
        for x in points:
            for v in x:
                out.write(f"{v:.17g}\n")


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in SCENES:
        sys.exit(__doc__)
    cameras, points, observations = scene(*SCENES[sys.argv[1]])
    write(sys.argv[2], cameras, points, observations)
    print(f"{sys.argv[1]}: {len(cameras)} cameras, {len(points)} points, {len(observations)} observations")


if __name__ == "__main__":
    main()
