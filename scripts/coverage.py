#!/usr/bin/env python3
"""Writes docs/coverage.md: every public member of the nine MRPT 2.5.8 classes
rigid mirrors, with the rigid C function and the rigid.hpp member that cover
it, or the reason it is not provided.

The members are read from Debian's MRPT headers by clang's AST (clang-19,
as the fuzz step installs it): the public methods, constructors, operators
and data members each class declares (overloads counted once). rigid.hpp's
classes are read from include/rigid.hpp: a member of the same name in the
class of the same name covers the MRPT one, its C functions are the
`rigid_*` names its doc comments cite. Members that rigid does not provide
take their reason from docs/data/coverage_reasons.csv (class or `*`, member,
reason); a member with neither fails the script (exit 1), so the table is
complete. `--check` compares the table with the committed one instead of
writing it.

Usage: coverage.py [--check]
"""
import concurrent.futures
import csv
import datetime
import glob
import json
import os
import platform
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "coverage.md")
REASONS = os.path.join(ROOT, "docs", "data", "coverage_reasons.csv")
UNITTESTS_BEGIN, UNITTESTS_END = "<!-- mrpt-unittests: begin -->", "<!-- mrpt-unittests: end -->"

# (MRPT class as the AST names it, its rigid.hpp class, the AST filter).
CLASSES = [
    ("CPose3D", "CPose3D", "CPose3D"),
    ("CPose3DQuat", "CPose3DQuat", "CPose3D"),
    ("CQuaternion", "CQuaternion", "CQuaternion"),
    ("SO<3>", "SO<3>", "Lie::SO"),
    ("SE<3>", "SE<3>", "Lie::SE"),
    ("CPose3DPDFGaussian", "CPose3DPDFGaussian", "CPose3D"),
    ("CPose3DPDFGaussianInf", "CPose3DPDFGaussianInf", "CPose3D"),
    ("CPose3DQuatPDFGaussian", "CPose3DQuatPDFGaussian", "CPose3D"),
    ("CPose3DQuatPDFGaussianInf", "CPose3DQuatPDFGaussianInf", "CPose3D"),
    ("CMatrixFixed", "CMatrixFixed", "CMatrixFixed"),
    ("CPoint3D", "CPoint3D", "CPoint3D"),
    ("TPoint3D_", "TPoint3D", "TPoint3D_"),
    ("TPose3D", "TPose3D", "TPose3D"),
]

# The MRPT base classes whose public members each class inherits.
BASES = {
    "CPose3D": ["CPoseOrPoint"],
    "CPose3DQuat": ["CPoseOrPoint"],
    "CPose3DPDFGaussian": ["CPose3DPDF", "CProbabilityDensityFunction"],
    "CPose3DPDFGaussianInf": ["CPose3DPDF", "CProbabilityDensityFunction"],
    "CPose3DQuatPDFGaussian": ["CPose3DQuatPDF", "CProbabilityDensityFunction"],
    "CPose3DQuatPDFGaussianInf": ["CPose3DQuatPDF", "CProbabilityDensityFunction"],
    "CMatrixFixed": ["MatrixBase", "MatrixVectorBase"],
    "CPoint3D": ["CPoint", "CPoseOrPoint"],
    "TPoint3D_": ["TPoint3D_data", "TPoseOrPoint"],
    "TPose3D": ["TPoseOrPoint"],
}

# The rigid.hpp base classes whose members each rigid.hpp class inherits.
RIGID_BASES = {
    "CPose3DPDFGaussian": ["CPose3DPDF"],
    "CPose3DPDFGaussianInf": ["CPose3DPDF"],
    "CPose3DQuatPDFGaussian": ["CPose3DQuatPDF"],
    "CPose3DQuatPDFGaussianInf": ["CPose3DQuatPDF"],
    "CMatrixFixed": ["MatrixOps"],
    "TPoint3D": ["VectorForm"],
    "TPose3D": ["VectorForm"],
}

# MRPT matrix members that rigid's CMatrixFixed takes from its base class
# Eigen::Matrix: MRPT's own are thin wrappers of these same Eigen members
# (MatrixVectorBase, MatrixBase), so name, arguments and behaviour agree.
EIGEN_MEMBERS = {
    "CMatrixFixed": {"array", "block", "coeff", "coeffRef", "col", "row", "data", "fill", "head", "tail",
                     "maxCoeff", "minCoeff", "norm", "operator()", "operator[]", "operator*", "operator*=",
                     "operator==", "operator!=", "setConstant", "setZero", "sum", "swap", "trace", "transpose",
                     "inverse", "Constant", "derived", "dot"},
}

SOURCE = """
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/CQuaternion.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/math/TPose3D.h>
#include <mrpt/poses/CPoint3D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPose3DPDFGaussianInf.h>
#include <mrpt/poses/CPose3DQuat.h>
#include <mrpt/poses/CPose3DQuatPDFGaussian.h>
#include <mrpt/poses/CPose3DQuatPDFGaussianInf.h>
#include <mrpt/poses/Lie/SE.h>
#include <mrpt/poses/Lie/SO.h>
"""


def ast_nodes(filter_name):
    includes = [f"-I{d}" for d in sorted(glob.glob("/usr/include/mrpt/*/include"))]
    cmd = ["clang++-19", "-std=c++17", "-fsyntax-only", *includes, "-I/usr/include/eigen3", "-x", "c++", "-",
           "-Xclang", "-ast-dump=json", "-Xclang", "-ast-dump-filter", "-Xclang", filter_name]
    text = subprocess.run(cmd, input=SOURCE, capture_output=True, text=True, check=True).stdout
    dec, i, out = json.JSONDecoder(), 0, []
    while i < len(text):
        while i < len(text) and text[i].isspace():
            i += 1
        if i >= len(text):
            break
        node, i = dec.raw_decode(text, i)
        out.append(node)
    return out


def record_name(node):
    """The class name of a record or specialization node, e.g. `SO<3>`."""
    name = node.get("name", "")
    if node.get("kind") == "ClassTemplateSpecializationDecl":
        args = [d for d in node.get("inner", []) if d.get("kind") == "TemplateArgument"]
        vals = [str(a.get("value", a.get("type", {}).get("qualType", "?"))) for a in args]
        return f"{name}<{', '.join(vals)}>"
    return name


def public_members(record):
    access = "public" if record.get("tagUsed") == "struct" else "private"
    names = set()
    for d in record.get("inner", []):
        kind = d.get("kind")
        if kind == "AccessSpecDecl":
            access = d.get("access")
            continue
        if access != "public" or d.get("isImplicit"):
            continue
        if kind in ("CXXMethodDecl", "CXXConstructorDecl", "CXXConversionDecl", "FieldDecl", "VarDecl"):
            names.add(d["name"])
        elif kind == "FunctionTemplateDecl":
            names.add(d["name"])
    return names


def mrpt_members():
    """{class: {member: where}}, where "" (declared) or the base class."""
    declared = mrpt_declared(sorted({f for _, _, f in CLASSES}), {c for c, _, _ in CLASSES})
    bases = mrpt_declared(sorted({b for bs in BASES.values() for b in bs}), {b for bs in BASES.values() for b in bs})
    out = {}
    for cls, _, _ in CLASSES:
        members = {m: "" for m in declared.get(cls, set())}
        for b in BASES.get(cls, []):
            for m in bases.get(b, set()):
                members.setdefault(m, b)
        out[cls] = members
    return out


def mrpt_declared(filters, wanted):
    found = {}
    # One clang per filter, as many at once as there are cores (in order).
    with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        dumps = list(pool.map(ast_nodes, filters))
    for nodes in dumps:
        for node in nodes:
            stack = [node]
            while stack:
                n = stack.pop()
                if n.get("kind") in ("CXXRecordDecl", "ClassTemplateSpecializationDecl") and n.get("completeDefinition"):
                    name = record_name(n)
                    if name in wanted:
                        found.setdefault(name, set()).update(public_members(n))
                if n.get("kind") == "ClassTemplateDecl":
                    stack.extend(n.get("inner", []))
    for c in wanted:
        base = c.split("<")[0]
        found.setdefault(c, set())
        found[c] = {m for m in found[c] if m != base and not m.startswith(base + "<")}  # constructors
    return found


DECL = re.compile(
    r"^(?:template <[^>]*>\s*)?(?:static |explicit |inline |virtual |constexpr |const |friend )*"
    r"(?:[\w:<>,\*&]+\s+)*?\b(operator[^\s(]+|~?\w+)\s*\("
)
FIELD = re.compile(r"^(?:static |constexpr |const )*[\w:<>, ]+?\s(\w+)(?:\{[^}]*\}| = [^;]+)?;")
NOT_DECL = ("return", "check(", "if ", "for ", "while ", "else", "case ", "throw", "using ", "typedef")


def hpp_classes():
    """Each rigid.hpp class body: {class: {member: [C functions]}}, plus the
    free operators {class: {operator}}."""
    text = open(os.path.join(ROOT, "include", "rigid.hpp"), encoding="utf-8").read()
    classes = {}
    for m in re.finditer(r"^(?:template <[^>]*>\s*)?(class|struct) (\w+(?:<\d>)?) (?::[^{]*)?\{", text, re.M):
        name, i, depth = m.group(2), m.end(), 1
        public = m.group(1) == "struct"
        while depth:
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        members, doc, current, depth = {}, [], None, 0
        for line in text[m.end():i - 1].splitlines():
            stripped = line.strip()
            if depth == 0 and stripped in ("public:", "private:", "protected:"):
                public, current = stripped == "public:", None
                continue
            if not public:
                continue
            if depth == 0 and (stripped.startswith("/**") or stripped.startswith("*")):
                doc += re.findall(r"`(rigid_\w+)`", stripped)
            elif depth == 0 and stripped and not stripped.startswith(NOT_DECL):
                d = DECL.match(stripped) or FIELD.match(stripped)
                if d:
                    current = d.group(1)
                    members.setdefault(current, []).extend(doc)
                doc = []
            if current:
                members[current].extend(re.findall(r"\b(rigid_[a-z0-9_]+)\(", line))
            depth += line.count("{") - line.count("}")
        classes.setdefault(name, {}).update(members)
    for cls, bases in RIGID_BASES.items():
        for b in bases:
            for member, funcs in classes.get(b, {}).items():
                classes.setdefault(cls, {}).setdefault(member, funcs)
    free = {}
    for m in re.finditer(r"^inline [\w:<>&\s]+?\b(operator\S+?)\(\s*const (\w+)&", text, re.M):
        free.setdefault(m.group(2), set()).add(m.group(1))
    return classes, free


def reasons():
    out = {}
    with open(REASONS, encoding="utf-8") as f:
        for row in csv.reader(f):
            if row and not row[0].startswith("#"):
                out[(row[0], row[1])] = row[2]
    return out


def table():
    mrpt, (hpp, free), why = mrpt_members(), hpp_classes(), reasons()
    rows, missing, counts = [], [], {}
    for cls, rcls, _ in CLASSES:
        have = hpp.get(rcls, {})
        for member in sorted(mrpt[cls]):
            base = mrpt[cls][member]
            c_funcs = sorted(set(have.get(member, [])))
            if member in have or member in free.get(rcls, set()):
                status, note = "covered", ""
                hpp_name = f"`{rcls}::{member}`"
            elif member in EIGEN_MEMBERS.get(rcls, set()):
                status, note = "covered", ""
                hpp_name = f"`Eigen::Matrix::{member}` (base of `{rcls}`)"
            else:
                status = "not provided"
                note = why.get((cls, member)) or why.get((base, member)) or why.get(("*", member))
                hpp_name = ""
                if note is None:
                    missing.append(f"{cls}::{member}")
                    continue
            counts[status] = counts.get(status, 0) + 1
            cf = ", ".join(f"`{c}`" for c in c_funcs)
            where = f" (from `{base}`)" if base else ""
            rows.append(f"| `{cls}` | `{member}`{where} | {cf} | {hpp_name} | {status}{': ' + note if note else ''} |")
    return rows, missing, counts


def main():
    rows, missing, counts = table()
    if missing:
        sys.exit("no rigid.hpp member and no reason in docs/data/coverage_reasons.csv for: " + ", ".join(missing))
    total = sum(counts.values())
    body = [
        f"{total} public members (overloads counted once) of the nine classes in MRPT 2.5.8's headers, with "
        "those they inherit from `CPoseOrPoint`, `CPose3DPDF`, `CPose3DQuatPDF` and `CProbabilityDensityFunction`: "
        f"{counts.get('covered', 0)} covered by rigid.hpp (and the C functions its members call), "
        f"{counts.get('not provided', 0)} not provided, each with its reason.",
        "",
        "| MRPT class | member | rigid C function | rigid.hpp | status |",
        "|---|---|---|---|---|",
        *rows,
    ]
    # rigid.hpp's public members with no MRPT namesake: beyond MRPT.
    hpp, _ = hpp_classes()
    mrpt = mrpt_members()
    helpers = {"c", "cp", "from_c", "static_assert"}
    beyond = []
    for cls, rcls, _ in CLASSES:
        for member, funcs in sorted(hpp.get(rcls, {}).items()):
            if member not in mrpt[cls] and member not in helpers and member != rcls.split("<")[0]:
                cf = ", ".join(f"`{c}`" for c in sorted(set(funcs)))
                beyond.append(f"| `{rcls}` | `{member}` | {cf} |")
    body += [
        "",
        "## Beyond MRPT",
        "",
        "rigid.hpp members with no MRPT namesake in these classes (besides `c()`, `cp()` and `from_c`, the C record):",
        "",
        "| rigid.hpp class | member | rigid C function |",
        "|---|---|---|",
        *beyond,
    ]
    current = open(OUT, encoding="utf-8").read() if os.path.exists(OUT) else ""
    unittests = ""  # the section scripts/mrpt_unittests.py writes, kept as it is
    if UNITTESTS_BEGIN in current and UNITTESTS_END in current:
        unittests = current[current.index(UNITTESTS_BEGIN):current.index(UNITTESTS_END) + len(UNITTESTS_END)]
        current = current[:current.index(UNITTESTS_BEGIN)].rstrip("\n") + "\n"
    if "--check" in sys.argv:
        old = current.rstrip("\n").split("\n") + [""]
        start = next((i for i, line in enumerate(old) if line == body[0]), None)
        if start is None or old[start:] != body + [""]:
            sys.exit("docs/coverage.md is out of date: run python3 scripts/coverage.py")
        print(f"coverage: {total} members, {counts.get('covered', 0)} covered; docs/coverage.md is current")
        return
    head = [
        "# Coverage of MRPT's members",
        "",
        f"Written by `python3 scripts/coverage.py` on {datetime.date.today()} ({platform.machine()}; "
        "clang-19 reading Debian's MRPT 2.5.8 headers).",
        "",
    ]
    text = "\n".join(head + body) + "\n"
    if unittests:
        text += "\n" + unittests + "\n"
    open(OUT, "w", encoding="utf-8").write(text)
    print(f"coverage: {total} members, {counts.get('covered', 0)} covered -> docs/coverage.md")


if __name__ == "__main__":
    main()
