#!/usr/bin/env python3
"""Builds MRPT 2.5.8's own SE(3) unit tests twice, against Debian's MRPT and
against rigid.hpp, runs both and writes the per-file counts into
docs/coverage.md (between the `mrpt-unittests` markers).

MRPT's test files are read from MRPT_SRC (a checkout of tag 2.5.8 of the
public repository MRPT/mrpt) and never copied into the project. The rigid
build compiles each file unmodified with an include directory in which every
`<mrpt/...>` header the file names is one line, `#include <rigid_mrpt.hpp>`
(include/rigid_mrpt.hpp: MRPT's namespaces onto rigid's). Where a whole file
does not compile, each TEST is compiled alone (the file's other top-level
declarations kept, the other TESTs left out), so one missing member costs
only the TESTs that use it. A TEST that names a 2D class (CPose2D, CPoint2D,
TPose2D, TPoint2D, CPosePDF…, SO/SE_average<2>) is out of scope and listed
as such.

With --sanitize each rigid build is also made with ASan and UBSan and run.

Usage: mrpt_unittests.py MRPT_SRC [--sanitize] [--no-write] [--jobs N] [--only NAME]
"""
import argparse
import concurrent.futures
import datetime
import os
import platform
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build", "mrpt-unittests")
FILES = [
    "libs/poses/src/CPose3D_unittest.cpp",
    "libs/poses/src/CPose3DQuat_unittest.cpp",
    "libs/poses/src/CQuaternion_unittest.cpp",
    "libs/poses/src/CPose3DPDFGaussian_unittest.cpp",
    "libs/poses/src/CPose3DQuatPDFGaussian_unittest.cpp",
    "libs/poses/src/CPose3DInterpolator_unittest.cpp",
    "libs/poses/src/SO_SE_average_unittest.cpp",
    "libs/poses/src/Lie/LieTraits_unittest.cpp",
    "libs/math/src/CMatrixFixed_unittest.cpp",
    "libs/math/src/slerp_unittest.cpp",
]
OUT_OF_SCOPE = re.compile(
    r"\b(CPose2D|CPoint2D|TPose2D|TPoint2D|CPosePDF\w*|CPoint2DPDF\w*|SO_average<2>|SE_average<2>|SO<2>|SE<2>)(?!\w)"
)
MARK_BEGIN = "<!-- mrpt-unittests: begin -->"
MARK_END = "<!-- mrpt-unittests: end -->"
EIGEN = "/usr/include/eigen3"
MRPT_LIBS = ["mrpt-poses", "mrpt-math", "mrpt-random", "mrpt-system", "mrpt-core", "mrpt-serialization",
             "mrpt-rtti", "mrpt-io", "mrpt-config", "mrpt-containers"]


def strip_code(text):
    """The text with comments, strings and character literals blanked (same length)."""
    out = list(text)
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out[i:j] = " " * (j - i)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out[i:j] = [ch if ch == "\n" else " " for ch in text[i:j]]
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out[i + 1:j] = " " * (j - i - 1)
            i = j + 1
        else:
            i += 1
    return "".join(out)


def split_tests(text):
    """[(name, start, end)] of the top-level TEST / TEST_F blocks."""
    code = strip_code(text)
    tests = []
    for m in re.finditer(r"^TEST(_F)?\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)", code, re.M):
        i = code.index("{", m.end())
        depth = 0
        for j in range(i, len(code)):
            if code[j] == "{":
                depth += 1
            elif code[j] == "}":
                depth -= 1
                if depth == 0:
                    break
        tests.append((m.group(2) + "." + m.group(3), m.start(), j + 1))
    return tests


def tainted_names(code):
    """{name: 2D class} of the declarations outside the TESTs that use a 2D
    class: functions (by their bodies), aliases and typedefs, and whatever
    calls or names one of those, to a fixed point."""
    defs = []
    for m in re.finditer(r"\b(\w+)\s*\((?:[^()]|\([^()]*\))*\)\s*(?:const\s*)?(?:override\s*)?\{", code):
        i = m.end() - 1
        depth = 0
        for j in range(i, len(code)):
            depth += {"{": 1, "}": -1}.get(code[j], 0)
            if depth == 0:
                break
        defs.append((m.group(1), code[m.start():j + 1], m.start(), j + 1))
    for m in re.finditer(r"\busing\s+(\w+)\s*=([^;]*);|\btypedef\b([^;]*\b)(\w+)\s*;", code):
        defs.append((m.group(1) or m.group(4), m.group(0), m.start(), m.end()))
    taint = {}
    changed = True
    while changed:
        changed = False
        for name, body, _, _ in defs:
            if name in taint:
                continue
            hit = OUT_OF_SCOPE.search(body)
            why = hit.group(1) if hit else next((taint[t] for t in taint if re.search(r"\b%s\b" % t, body)), None)
            if why:
                taint[name] = why
                changed = True
    spans = [(a, b) for name, _, a, b in defs if name in taint]
    return taint, spans


def blank_spans(text, spans):
    """The text with each span blanked from the start of its line (and a
    `template <...>` line just above it), newlines kept."""
    out = text
    for a, b in sorted(spans, reverse=True):
        a = text.rfind("\n", 0, a) + 1
        prev = text.rfind("\n", 0, max(a - 1, 0)) + 1
        if text[prev:a].strip().startswith("template"):
            a = prev
        out = out[:a] + "".join(ch if ch == "\n" else " " for ch in out[a:b]) + out[b:]
    return out


def out_of_scope(head_and_body, taint):
    """The 2D class a TEST uses, directly or through a tainted name, or None."""
    hit = OUT_OF_SCOPE.search(head_and_body)
    if hit:
        return hit.group(1)
    for t, why in taint.items():
        if re.search(r"\b%s\b" % t, head_and_body):
            return why
    return None


def run(cmd, log, cwd=None, env=None):
    with open(log, "w") as f:
        f.write(" ".join(cmd) + "\n")
        f.flush()
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=cwd, env=env).returncode


def gtest_results(exe, log, env=None):
    """{test name: passed} from one run of a googletest program."""
    out = os.path.join(os.path.dirname(log), os.path.basename(exe) + ".results")
    run([exe, "--gtest_brief=0", "--gtest_color=no"], out, env=env)
    res = {}
    with open(out) as f:
        for line in f:
            m = re.match(r"\[\s+(OK|FAILED)\s+\] (\w+\.\w+) \(", line)
            if m:
                res[m.group(2)] = m.group(1) == "OK"
    return res


class Builder:
    def __init__(self, src, sanitize):
        self.src = src
        self.sanitize = sanitize
        self.shim = os.path.join(BUILD, "shim")
        mrpt_inc = sorted(os.path.join("/usr/include/mrpt", d, "include") for d in os.listdir("/usr/include/mrpt")
                          if os.path.isdir(os.path.join("/usr/include/mrpt", d, "include")))
        tests_inc = os.path.join(src, "tests", "include")
        base = ["g++", "-std=c++17", "-O1", "-g0", "-w", "-I" + EIGEN, "-I" + tests_inc]
        san = ["-fsanitize=address,undefined", "-fno-sanitize-recover=undefined", "-fno-omit-frame-pointer"]
        self.mrpt = base + ["-I" + i for i in mrpt_inc] + ["-DMRPT_NO_WARN_BIG_HDR"]
        self.mrpt_link = ["-l" + l for l in MRPT_LIBS] + ["-lgtest", "-lgtest_main", "-lpthread"]
        self.rigid = base + ["-I" + self.shim, "-I" + os.path.join(ROOT, "include")]
        self.rigid_link = [os.path.join(ROOT, "target", "release", "librigid.a"), "-lgtest", "-lgtest_main",
                           "-lpthread", "-ldl", "-lm"]
        self.san = san

    def make_shim(self, texts):
        """One forwarding header for every <mrpt/...> the files include."""
        if os.path.isdir(self.shim):
            shutil.rmtree(self.shim)
        for text in texts:
            for inc in re.findall(r"#include\s*<(mrpt/[^>]+)>", text):
                path = os.path.join(self.shim, inc)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as f:
                    f.write("#include <rigid_mrpt.hpp>\n")

    def build(self, which, cpp, exe):
        flags, link = (self.mrpt, self.mrpt_link) if which == "mrpt" else (self.rigid, self.rigid_link)
        if which == "rigid-san":
            flags, link = self.rigid + self.san, self.san + self.rigid_link
        log = exe + ".log"
        ok = run(flags + ["-o", exe, cpp] + link, log) == 0
        return ok, log


def first_error(log):
    with open(log, errors="replace") as f:
        for line in f:
            if "error:" in line:
                return re.sub(r"^.*?error: ", "", line.strip())[:160]
    return "link or other failure (see log)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mrpt_src")
    ap.add_argument("--sanitize", action="store_true", help="also build and run rigid's with ASan and UBSan")
    ap.add_argument("--no-write", action="store_true", help="print the table, do not touch docs/coverage.md")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--only", help="only the files whose name contains this")
    args = ap.parse_args()
    files = [f for f in FILES if not args.only or args.only in f]
    os.makedirs(BUILD, exist_ok=True)
    b = Builder(os.path.abspath(args.mrpt_src), args.sanitize)
    texts = {}
    for rel in files:
        with open(os.path.join(b.src, rel)) as f:
            texts[rel] = f.read()
    b.make_shim(texts.values())
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0", UBSAN_OPTIONS="print_stacktrace=1")

    def one_file(rel):
        text = texts[rel]
        stem = os.path.splitext(os.path.basename(rel))[0]
        d = os.path.join(BUILD, stem)
        os.makedirs(d, exist_ok=True)
        tests = split_tests(text)
        code = strip_code(text)
        rest = code
        for _, s, e in tests:
            rest = rest[:s] + " " * (e - s) + rest[e:]
        taint, spans = tainted_names(rest)
        cpp = os.path.join(b.src, rel)
        row = {"file": rel, "tests": [], "mrpt": {}, "rigid": {}, "san": {}, "errors": {}}
        ok, _ = b.build("mrpt", cpp, os.path.join(d, "mrpt"))
        row["mrpt"] = gtest_results(os.path.join(d, "mrpt"), os.path.join(d, "mrpt.log")) if ok else {}
        ok, log = b.build("rigid", cpp, os.path.join(d, "rigid"))
        if ok:
            row["rigid"] = gtest_results(os.path.join(d, "rigid"), log, env)
            if args.sanitize:
                sok, slog = b.build("rigid-san", cpp, os.path.join(d, "rigid-san"))
                if sok:
                    row["san"] = gtest_results(os.path.join(d, "rigid-san"), slog, env)
        for name, s, e in tests:
            scope = out_of_scope(code[s:e], taint)
            row["tests"].append((name, scope))
            if ok or scope:
                continue
            # The file without the other TESTs.
            # The file without the other TESTs and the declarations only 2D TESTs use.
            part = blank_spans(text, spans + [(s2, e2) for other, s2, e2 in tests if other != name])
            tcpp = os.path.join(d, name.replace(".", "_") + ".cpp")
            with open(tcpp, "w") as f:
                f.write('#line 1 "%s"\n' % cpp + part)
            tok, tlog = b.build("rigid", tcpp, tcpp[:-4])
            if tok:
                row["rigid"].update(gtest_results(tcpp[:-4], tlog, env))
                if args.sanitize:
                    sok, slog = b.build("rigid-san", tcpp, tcpp[:-4] + "-san")
                    if sok:
                        row["san"].update(gtest_results(tcpp[:-4] + "-san", slog, env))
            else:
                row["errors"][name] = first_error(tlog)
        if not ok:
            for name, _ in row["tests"]:
                if name not in row["rigid"] and name not in row["errors"]:
                    row["errors"].setdefault(name, "out of scope")
        return row

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        rows = list(ex.map(one_file, files))

    lines = [MARK_BEGIN, "", "## MRPT's own unit tests against rigid.hpp", ""]
    lines.append("Written by `bash scripts/mrpt_unittests.sh MRPT_SRC%s` on %s (%s; g++ %s, googletest from "
                 "Debian's libgtest-dev), MRPT_SRC a checkout of tag 2.5.8 of MRPT/mrpt. Each file is built "
                 "unmodified against Debian's MRPT 2.5.8 and against include/rigid_mrpt.hpp; a TEST that "
                 "names a 2D class is out of scope." % (" --sanitize" if args.sanitize else "",
                                                       datetime.date.today().isoformat(), platform.machine(),
                                                       compiler_version()))
    san_head = " pass with rigid, ASan + UBSan |" if args.sanitize else ""
    lines += ["", "| file | TESTs | in scope | pass with MRPT | compile with rigid | pass with rigid |" + san_head,
              "|---|---:|---:|---:|---:|---:|" + ("---:|" if args.sanitize else "")]
    tot = [0] * (6 if args.sanitize else 5)
    detail = []
    for r in rows:
        scope = [n for n, s in r["tests"] if s is None]
        mrpt_pass = sum(1 for n in scope if r["mrpt"].get(n))
        comp = sum(1 for n in scope if n in r["rigid"])
        rpass = sum(1 for n in scope if r["rigid"].get(n))
        vals = [len(r["tests"]), len(scope), mrpt_pass, comp, rpass]
        if args.sanitize:
            vals.append(sum(1 for n in scope if r["san"].get(n)))
        tot = [a + v for a, v in zip(tot, vals)]
        lines.append("| `%s` | %s |" % (os.path.basename(r["file"]), " | ".join(map(str, vals))))
        for n, s in r["tests"]:
            if s is not None:
                detail.append("| `%s` | out of scope: uses `%s` |" % (n, s))
            elif n not in r["rigid"]:
                detail.append("| `%s` | does not compile: %s |" % (n, r["errors"].get(n, "?").replace("|", "\\|")))
            elif not r["rigid"][n]:
                detail.append("| `%s` | fails |" % n)
            elif args.sanitize and not r["san"].get(n):
                detail.append("| `%s` | fails under ASan + UBSan |" % n)
    lines.append("| all | %s |" % " | ".join("**%d**" % v for v in tot))
    if detail:
        lines += ["", "| TEST | with rigid.hpp |", "|---|---|"] + detail
    lines += ["", MARK_END]
    table = "\n".join(lines) + "\n"
    print(table)
    if not args.no_write and not args.only:
        path = os.path.join(ROOT, "docs", "coverage.md")
        with open(path) as f:
            doc = f.read()
        if MARK_BEGIN in doc:  # the section is the file's last (scripts/coverage.py keeps it there)
            doc = doc[:doc.index(MARK_BEGIN)]
        doc = doc.rstrip("\n") + "\n\n" + table
        with open(path, "w") as f:
            f.write(doc)
    return 0


def compiler_version():
    out = subprocess.run(["g++", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
    return out or "?"


if __name__ == "__main__":
    sys.exit(main())
