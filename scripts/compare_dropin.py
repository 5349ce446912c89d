#!/usr/bin/env python3
"""Runs c_tests/dropin/dropin.cpp's two builds (against MRPT and against
rigid.hpp) and requires their outputs to agree line for line: the same
labels, every number within 1e-12 · max(1, |MRPT's|).

Usage: compare_dropin.py MRPT_BUILD RIGID_BUILD
"""
import subprocess
import sys

TOL = 1e-12


def run(exe):
    return subprocess.run([exe], check=True, capture_output=True, text=True).stdout.splitlines()


def split(line):
    """The label (the words that are not numbers) and the numbers."""
    words = line.split()
    values = []
    for w in reversed(words):
        try:
            values.append(float(w))
        except ValueError:
            break
    values.reverse()
    return " ".join(words[: len(words) - len(values)]), values


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    mrpt, rigid = run(sys.argv[1]), run(sys.argv[2])
    if len(mrpt) != len(rigid):
        sys.exit(f"FAIL: {len(mrpt)} lines from MRPT, {len(rigid)} from rigid")
    worst, values, labels = {}, 0, set()
    for k, (a, b) in enumerate(zip(mrpt, rigid)):
        la, va = split(a)
        if a == b and "nan" not in a and "inf" not in a:
            # The same text: every number equal and finite.
            labels.add(la)
            values += len(va)
            worst.setdefault(la, 0.0)
            continue
        lb, vb = split(b)
        if la != lb or len(va) != len(vb):
            sys.exit(f"FAIL line {k + 1}: MRPT '{a[:80]}' / rigid '{b[:80]}'")
        labels.add(la)
        values += len(va)
        errors = [abs(x - y) / max(1.0, abs(x)) for x, y in zip(va, vb)]
        for x, y, e in zip(va, vb, errors):
            if not e <= TOL:
                sys.exit(f"FAIL line {k + 1} ({la}): MRPT {x!r}, rigid {y!r}, error {e:.3g}")
        worst[la] = max([worst.get(la, 0.0), *errors])
    for la in sorted(worst, key=worst.get, reverse=True)[:5]:
        print(f"  {la}: worst {worst[la]:.3g}")
    print(f"ok    {len(mrpt)} lines, {len(labels)} kinds, {values} numbers: MRPT and rigid.hpp agree within {TOL:g}")


main()
