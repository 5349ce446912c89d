#!/usr/bin/env python3
"""Writes tests/data/trig_reference.txt: sin x and cos x at 60 digits
(mpmath) for the accuracy test of rigid's `trig::sin_cos`.

Each line is `x sin_r sin_d cos_r cos_d`: the input, and for each function
the exact value rounded to double (r) and what that rounding left out (d,
the exact value minus r, rounded), so the test measures ulps with a
fraction. Inputs: the angles of poses (|x| ≤ 2π), the half angles, tiny and
huge ones, the doubles nearest k·π/2 (where the reduction cancels), both
sides of the π/4 quadrant boundaries, and the ends of the polynomial path.

Run: python3 scripts/trig_reference.py > tests/data/trig_reference.txt

With --atan2 it writes instead tests/data/atan2_reference.txt, the lines
`y x atan2_r atan2_d` for `trig::atan2`: the (sin θ, cos θ) of angles over
the circle at every scale of the double range, both sides of |y| = |x| and of
the axes, results near ±π, and tiny and subnormal ratios.

With --coefficients it prints instead the polynomials of src/geometry/trig.rs:
Chebyshev fits (mpmath's chebyfit) in z = x² on [0, (π/4)²] of
(sin x/x − 1)/z (degree 6) and (cos x − 1 + z/2)/z² (degree 5), and on
[0, (7/16)²] of (atan u/u − 1)/z (degree 11), their coefficients rounded to
doubles, and the worst relative error each then leaves in sin x, cos x or
atan u; then atan(1/2) and π/4 as a double and its rounding.
"""
import math
import random
import sys

import mpmath as mp

mp.mp.dps = 60


def inputs():
    rng = random.Random(20261220)
    xs = [rng.uniform(-math.pi, math.pi) for _ in range(6000)]
    xs += [rng.uniform(-2 * math.pi, 2 * math.pi) for _ in range(2000)]
    xs += [math.copysign(10.0 ** rng.uniform(-300, 6.5), rng.uniform(-1, 1)) for _ in range(2000)]
    for k in list(range(1, 64)) + [rng.randrange(64, 1 << 20) for _ in range(300)] + [(1 << 20) - 1]:
        near = float(k * mp.pi / 2)
        for steps in range(-2, 3):
            x = near
            for _ in range(abs(steps)):
                x = math.nextafter(x, math.copysign(math.inf, steps))
            xs += [x, -x]
    for k in range(1, 16, 2):
        q = float(k * mp.pi / 4)
        xs += [math.nextafter(q, 0.0), q, math.nextafter(q, math.inf)]
    xs += [0.0, -0.0, 5e-324, 2.2250738585072014e-308, 1e-8, 1.0, 1e6, -1e6,
           math.nextafter(1e6, 0.0), math.nextafter(1e6, math.inf), 1e15, 1e300]
    return xs


def atan2_inputs():
    rng = random.Random(20261225)
    pairs = []
    for _ in range(8000):
        t = rng.uniform(-math.pi, math.pi)
        k = 10.0 ** rng.choice([0, 0, 0, rng.uniform(-300, 300)])
        pairs.append((k * math.sin(t), k * math.cos(t)))
    for _ in range(1000):  # |y| = |x| within a few ulps: the branch switch
        a = 10.0 ** rng.uniform(-300, 300)
        sy, sx = rng.choice([-1, 1]), rng.choice([-1, 1])
        b = a
        for _ in range(rng.randrange(0, 4)):
            b = math.nextafter(b, rng.choice([0.0, math.inf]))
        pairs.append((sy * a, sx * b))
    for _ in range(1000):  # near the axes: results near 0, ±π/2, ±π
        a, e = rng.uniform(0.1, 10), 10.0 ** rng.uniform(-320, -1)
        pairs += [(e, -a), (-e, -a), (e, a), (a, e), (a, -e), (-a, e)]
    for t in (7 / 16, 11 / 16):  # where atan_unit changes its reduction
        for _ in range(200):
            x = 10.0 ** rng.uniform(-150, 150)
            y = t * x
            for _ in range(rng.randrange(0, 4)):
                y = math.nextafter(y, rng.choice([0.0, math.inf]))
            sy, sx = rng.choice([-1, 1]), rng.choice([-1, 1])
            pairs += [(sy * y, sx * x), (sx * x, sy * y)]
    pairs += [(5e-324, 1.0), (1.0, 5e-324), (5e-324, -1.0), (-5e-324, -1.0), (1e-300, 1e300), (1e300, -1e-300),
              (1.7976931348623157e308, 1.7976931348623157e308), (1.0, 1.0), (1.0, -1.0), (0.0, 1.0), (0.0, -1.0)]
    return pairs


def split(v):
    r = float(v)
    return r, float(v - mp.mpf(r))


def coefficients():
    trig_top = (mp.pi / 4) ** 2 * mp.mpf("1.0001")

    def sin_part(z):
        x = mp.sqrt(z)
        return (mp.sin(x) / x - 1) / z if z else mp.mpf(-1) / 6

    def cos_part(z):
        return (mp.cos(mp.sqrt(z)) - 1 + z / 2) / z**2 if z else mp.mpf(1) / 24

    def atan_part(z):
        u = mp.sqrt(z)
        return (mp.atan(u) / u - 1) / z if z else mp.mpf(-1) / 3

    atan_top = (mp.mpf(7) / 16) ** 2 * mp.mpf("1.0001")
    for name, f, terms, weight, top in (
        ("SIN", sin_part, 7, lambda z: mp.sqrt(z) * z / mp.sin(mp.sqrt(z)) if z else 0, trig_top),
        ("COS", cos_part, 6, lambda z: z * z / mp.cos(mp.sqrt(z)), trig_top),
        ("ATAN", atan_part, 12, lambda z: mp.sqrt(z) * z / mp.atan(mp.sqrt(z)) if z else 0, atan_top),
    ):
        poly = mp.chebyfit(f, [0, top], terms)
        c = [float(v) for v in reversed(poly)]
        worst = max(
            abs(weight(z) * (sum(mp.mpf(k) * z**i for i, k in enumerate(c)) - f(z)))
            for z in (top * i / 2000 for i in range(2001))
        )
        print(f"{name}: {c}  (worst {mp.nstr(worst, 3)} = 2^{mp.nstr(mp.log(worst, 2), 4)} relative)")
    for name, v in (("ATAN_HALF", mp.atan(mp.mpf(1) / 2)), ("PIO4", mp.pi / 4)):
        print(f"{name}: ({float(v)!r}, {float(v - mp.mpf(float(v)))!r})")


def main():
    if sys.argv[1:] == ["--coefficients"]:
        coefficients()
        return
    if sys.argv[1:] == ["--atan2"]:
        print("# Generated by scripts/trig_reference.py --atan2 (mpmath, 60 digits); do not edit.")
        print("# y x atan2_rounded atan2_rest")
        for y, x in atan2_inputs():
            print(" ".join(repr(f) for f in (y, x, *split(mp.atan2(mp.mpf(y), mp.mpf(x))))))
        return
    print("# Generated by scripts/trig_reference.py (mpmath, 60 digits); do not edit.")
    print("# x sin_rounded sin_rest cos_rounded cos_rest")
    for x in inputs():
        xm = mp.mpf(x)
        s, c = mp.sin(xm), mp.cos(xm)
        fields = [x, *split(s), *split(c)]
        print(" ".join(repr(f) for f in fields))


if __name__ == "__main__":
    main()
