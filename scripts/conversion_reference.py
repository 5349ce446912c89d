#!/usr/bin/env python3
"""Writes tests/data/conversion_reference.txt: the exact results (mpmath, 80
digits, rounded to double) of rigid's conversions and pose operations on
fixed inputs, for tests/conversion_accuracy.rs.

Every reference is computed at 80 digits from the exact double inputs written
in the file, by the textbook formula of the function (not rigid's algorithm):
  q2ypr    q → yaw, pitch, roll of q/‖q‖ (eq. 2.9: atan2 of R's entries),
           and R(q/‖q‖) to judge the angles as a rotation near the lock
  ypr2q    yaw, pitch, roll → q (eq. 2.3–2.6)
  ypr2R    yaw, pitch, roll → R (eq. 2.18)
  R2ypr    R → yaw, pitch, roll by eq. 2.20/2.22 on the given entries, and R
  q2R      q → R(q/‖q‖) (eq. 2.19 as corrected)
  R2q      R → the unit q (qr ≥ 0) of the given entries (Shepperd's pivot,
           exactly, then normalized)
  compose  [R_a t_a] ⊕ [R_b t_b] = [R_a R_b, R_a t_b + t_a] (eq. 5.1)
  inverse  [Rᵀ, −Rᵀ t] (eq. 6.5)
  point    R l + t (eq. 3.1);  invpoint  Rᵀ (g − t) (eq. 4.1)
  qcompose [t_a + R(q_a) t_b, normalize(q_a ⊗ q_b), qr ≥ 0] (eq. 5.5)
  qpoint   R(q/‖q‖) l + t (eq. 3.6)
  slerp    q0, q1, t → sin((1−t)h)/sin h·a + sin(t h)/sin h·b, a = q0/‖q0‖,
           b = ±q1/‖q1‖ (a·b ≥ 0), h = acos(a·b) (MRPT `mrpt::math::slerp`)
The inputs: tiny rotations (θ = 10⁻ᵏ, k = 1..15, either sign of q), pitch at
±(π/2 − 10⁻ᵏ), yaw and roll at ±(π − 10⁻ᵏ), each angle alone at ±10⁻ᵏ,
unnormalized quaternions (scales 1e-100 … 1e100), a fixed-seed bulk, and
translations from 1e-300 to 1e300; for slerp, pairs 10⁻ᵏ rad apart, π − 10⁻ᵏ
apart (a·b near 0), opposite signs, unnormalized, and a bulk, at t from 0 to 1.

Line format: `op input... | output...` (shortest round-trip doubles).
Run: python3 scripts/conversion_reference.py > tests/data/conversion_reference.txt
"""
import random
import mpmath as mp

mp.mp.dps = 80
PI = mp.pi


def rot_ypr(y, p, r):
    cy, sy, cp, sp, cr, sr = mp.cos(y), mp.sin(y), mp.cos(p), mp.sin(p), mp.cos(r), mp.sin(r)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def q_ypr(y, p, r):
    cy, sy = mp.cos(y / 2), mp.sin(y / 2)
    cp, sp = mp.cos(p / 2), mp.sin(p / 2)
    cr, sr = mp.cos(r / 2), mp.sin(r / 2)
    return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy]


def rot_q(q):
    n = mp.sqrt(sum(v * v for v in q))
    r, x, y, z = (v / n for v in q)
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - r * z), 2 * (x * z + r * y)],
        [2 * (x * y + r * z), 1 - 2 * (x * x + z * z), 2 * (y * z - r * x)],
        [2 * (x * z - r * y), 2 * (y * z + r * x), 1 - 2 * (x * x + y * y)],
    ]


def ypr_rot(m):
    c = mp.sqrt(m[0][0] ** 2 + m[1][0] ** 2)
    return [mp.atan2(m[1][0], m[0][0]), mp.atan2(-m[2][0], c), mp.atan2(m[2][1], m[2][2])]


def q_rot(m):
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr >= m[0][0] and tr >= m[1][1] and tr >= m[2][2]:
        s = 2 * mp.sqrt(1 + tr)
        q = [s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s]
    elif m[0][0] >= m[1][1] and m[0][0] >= m[2][2]:
        s = 2 * mp.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = [(m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s]
    elif m[1][1] >= m[2][2]:
        s = 2 * mp.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s]
    else:
        s = 2 * mp.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4]
    n = mp.sqrt(sum(v * v for v in q))
    sign = -1 if q[0] < 0 else 1
    return [sign * v / n for v in q]


def hamilton(a, b):
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def tr(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def d(v):
    """An mp value rounded to the nearest double."""
    return float(v)


def flat(m):
    return [v for row in m for v in row]


def mpf(v):
    return [mp.mpf(x) for x in v]


def line(op, ins, outs):
    print(op, " ".join(repr(float(v)) for v in ins), "|", " ".join(repr(d(v)) for v in outs))


def rotations(rng):
    """(yaw, pitch, roll) as doubles: the edge families and a bulk."""
    out = []
    half = float(PI / 2)
    for k in range(1, 16):
        e = 10.0 ** -k
        out += [(e, 0.0, 0.0), (0.0, -e, 0.0), (0.0, 0.0, e), (e, -2 * e, 0.5 * e), (-e, e, e)]
        out += [(rng.uniform(-3, 3), half - e, rng.uniform(-3, 3)), (0.3, -(half - e), -2.0),
                (float(PI) - e, half - e, 0.1), (0.0, half - e, 0.0)]
        out += [(float(PI) - e, 0.2, -0.4), (-(float(PI) - e), -0.1, float(PI) - e), (0.5, 0.1, -(float(PI) - e))]
    out += [(0.0, half, 0.0), (1.0, -half, 2.0), (0.0, 0.0, 0.0), (float(PI), 0.0, 0.0)]
    for _ in range(150):
        out.append((rng.uniform(-3.14, 3.14), rng.uniform(-1.57, 1.57), rng.uniform(-3.14, 3.14)))
    return out


def translation(rng, k):
    scale = [1.0, 1e-300, 1e-10, 1e10, 1e300, 3.0][k % 6]
    return [rng.gauss(0, 1) * scale for _ in range(3)]


def main():
    rng = random.Random(20261217)
    print("# Generated by scripts/conversion_reference.py (mpmath, 80 digits); do not edit.")
    rots = rotations(rng)
    qs = []
    for k, (y, p, r) in enumerate(rots):
        ye, pe, re_ = mp.mpf(y), mp.mpf(p), mp.mpf(r)
        line("ypr2R", [y, p, r], flat(rot_ypr(ye, pe, re_)))
        line("ypr2q", [y, p, r], q_ypr(ye, pe, re_))
        # The quaternion as a double input: either sign, some unnormalized.
        q = [d(v) for v in q_ypr(ye, pe, re_)]
        scale = [1.0, -1.0, 0.7, -1.9, 1e-100, 1e100][k % 6]
        q = [v * scale for v in q]
        qs.append(q)
        m = rot_q(mpf(q))
        yq = ypr_rot(m)
        line("q2ypr", q, yq + flat(m))
        line("q2R", q, flat(m))
        rd = [d(v) for v in flat(rot_ypr(ye, pe, re_))]
        md = [[mp.mpf(rd[3 * i + j]) for j in range(3)] for i in range(3)]
        line("R2ypr", rd, ypr_rot(md) + flat(md))
        line("R2q", rd, q_rot(md))
        t = translation(rng, k)
        line("point", rd + t + [1.5, -2.0, 0.25], [a + b for a, b in zip(mv(md, mpf([1.5, -2.0, 0.25])), mpf(t))])
        g = [rng.gauss(0, 1) * 10 for _ in range(3)]
        line("invpoint", rd + t + g, mv(tr(md), [a - b for a, b in zip(mpf(g), mpf(t))]))
        rt = tr(md)
        line("inverse", rd + t, flat(rt) + [-v for v in mv(rt, mpf(t))])
        line("qpoint", t + q + [1.5, -2.0, 0.25],
             [a + b for a, b in zip(mv(rot_q(mpf(q)), mpf([1.5, -2.0, 0.25])), mpf(t))])
    n = len(rots)
    for k in range(n):
        j = (7 * k + 3) % n
        ya, yb = rots[k], rots[j]
        ra = [d(v) for v in flat(rot_ypr(*mpf(ya)))]
        rb = [d(v) for v in flat(rot_ypr(*mpf(yb)))]
        ta, tb = translation(rng, k), translation(rng, k + 1)
        ma = [[mp.mpf(ra[3 * i + c]) for c in range(3)] for i in range(3)]
        mb = [[mp.mpf(rb[3 * i + c]) for c in range(3)] for i in range(3)]
        line("compose", ra + ta + rb + tb, flat(mul(ma, mb)) + [a + b for a, b in zip(mv(ma, mpf(tb)), mpf(ta))])
        qa, qb = qs[k], qs[j]
        h = hamilton(mpf(qa), mpf(qb))
        nh = mp.sqrt(sum(v * v for v in h))
        sign = -1 if h[0] < 0 else 1
        tq = [a + b for a, b in zip(mv(rot_q(mpf(qa)), mpf(tb)), mpf(ta))]
        line("qcompose", ta + qa + tb + qb, tq + [sign * v / nh for v in h])

    slerps(random.Random(20261225))


def slerp(q0, q1, t):
    a = [v / mp.sqrt(sum(w * w for w in q0)) for v in q0]
    b = [v / mp.sqrt(sum(w * w for w in q1)) for v in q1]
    c = sum(x * y for x, y in zip(a, b))
    if c < 0:
        b, c = [-v for v in b], -c
    h = mp.acos(min(c, mp.mpf(1)))
    if h == 0:
        return a
    wa, wb = mp.sin((1 - t) * h) / mp.sin(h), mp.sin(t * h) / mp.sin(h)
    return [wa * x + wb * y for x, y in zip(a, b)]


def slerps(rng):
    """slerp lines: q1 = q0 ⊗ exp of a rotation by θ about a random axis."""
    def unit_axis():
        v = [rng.gauss(0, 1) for _ in range(3)]
        n = mp.sqrt(sum(mp.mpf(x) ** 2 for x in v))
        return [mp.mpf(x) / n for x in v]

    def rotated(q, theta):
        u = unit_axis()
        e = [mp.cos(theta / 2)] + [mp.sin(theta / 2) * x for x in u]
        return hamilton(mpf(q), e)

    thetas = []
    for k in range(1, 16):
        e = mp.mpf(10) ** -k
        thetas += [e, PI - e, PI / 2 + e]
    thetas += [mp.mpf(0), PI, PI / 2, 2 * PI / 3] + [mp.mpf(rng.uniform(0, 3.14)) for _ in range(60)]
    ts = [0.0, 1e-10, 0.25, 0.5, 0.7, 1.0 - 1e-10, 1.0]
    for k, theta in enumerate(thetas):
        q0 = [rng.gauss(0, 1) for _ in range(4)]
        n = mp.sqrt(sum(mp.mpf(v) ** 2 for v in q0))
        q0 = [d(mp.mpf(v) / n) for v in q0]
        q1 = [d(v) for v in rotated(q0, theta)]
        # Either sign of q1, scales off the unit band and inside it (‖q‖² within 2⁻²⁸ of 1).
        q1 = [v * [1.0, -1.0, 0.5, -3.0, 1e-100, 1.0 - 1e-9][k % 6] for v in q1]
        q0 = [v * [1.0, 1.0, 2.0, 1.0 + 1e-9, 1.0, 1e-30][k % 6] for v in q0]
        for t in ts:
            line("slerp", q0 + q1 + [t], slerp(mpf(q0), mpf(q1), mp.mpf(t)))


if __name__ == "__main__":
    main()
