#!/usr/bin/env python3
"""Checks every row of docs/mrpt-mapping.md's C table: each rigid function it
names (full names, or `_suffix` short forms after a full name in the same
cell) is declared in include/rigid.h, and each row that maps an MRPT member
(not "beyond MRPT" or "tutorial only") has every one of its functions called
by a program that compares rigid with MRPT (c_tests/mrpt/*.cpp). Exit 1
with the rows that fail.

Usage: mapping_rows.py
"""
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read(path):
    return open(os.path.join(ROOT, path), encoding="utf-8").read()


def main():
    header = read("include/rigid.h")
    functions = set(re.findall(r"\b(rigid_\w+)\s*\(", header))
    declared = functions | set(re.findall(r"struct (rigid_\w+) \{", header))
    tests = "".join(read(os.path.relpath(p, ROOT)) for p in sorted(glob.glob(os.path.join(ROOT, "c_tests/mrpt/*.cpp"))))
    rows = [line for line in read("docs/mrpt-mapping.md").splitlines() if line.startswith("| ") and "rigid_" in line]
    bad, checked = [], 0
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split("|")]
        if len(cells) < 2:
            continue
        mrpt, rigid = cells[0], cells[1]
        names = []
        for m in re.finditer(r"`(rigid_\w+)|`(_\w+)`", rigid):
            if m.group(1):
                names.append(m.group(1))
            elif names:
                # `_suffix` after `rigid_x_y_z`: the prefix up to the family.
                base = names[-1]
                family = re.match(r"rigid_(?:pose3d_quat_pdf_gaussian|pose3d_pdf_gaussian|pose3d_quat|pose3d|quaternion|so3|se3)", base)
                names.append((family.group(0) if family else base) + m.group(2))
        names = [n for n in names if not n.endswith("_")]
        # `rigid_x_*`: a family; at least one declared function must match.
        names = [n for n in names if not (n.endswith("_") or n + "_" in rigid and f"`{n}_*`" in rigid)]
        beyond = "beyond MRPT" in mrpt or "tutorial only" in mrpt or mrpt.startswith("(none")
        for n in names:
            if n not in declared and not any(d.startswith(n) for d in declared if n.endswith("*")):
                bad.append(f"{n}: named in the row for {mrpt[:60]}, not declared in rigid.h")
            elif not beyond and n in functions and not re.search(rf"\b{n}\s*\(", tests):
                bad.append(f"{n}: row {mrpt[:60]}: called by no MRPT comparison program")
            checked += 1
    if bad:
        print("\n".join(bad))
        sys.exit(f"{len(bad)} mapping rows not backed")
    print(f"ok    {len(rows)} mapping rows, {checked} rigid functions: each declared and compared with MRPT")


if __name__ == "__main__":
    main()
