#!/usr/bin/env python3
"""Writes the table of every export of include/rigid.h for the ABI contract
test and the fuzz target: each function's parameters (C type and name), a
caller that passes them from generic arrays, and the set of statuses its
documentation lists ("Statuses: OK, ..."; "as `rigid_x`" inherits x's list,
"plus Y" adds to it); and, into the optional third file, the statuses each
export of the least-squares handle documents, for c_tests/problem_test.c.

Usage: gen_abi_table.py include/rigid.h out.h [handles.h]
"""
import re
import sys

STATUSES = [
    "OK", "NULL_ARGUMENT", "NON_FINITE", "ZERO_QUATERNION", "NOT_A_ROTATION",
    "NOT_SYMMETRIC_PSD", "INVALID_ARGUMENT", "PANIC", "BEHIND_CAMERA", "SINGULAR",
    "NOT_REPRESENTABLE", "PARSE_ERROR", "BUFFER_TOO_SMALL", "UNKNOWN_VARIABLE",
    "UNCONSTRAINED", "OUT_OF_MEMORY",
]

# How the harness fills or passes each parameter type.
KINDS = {
    "const struct rigid_pose3d *": "POSE3D",
    "struct rigid_pose3d *": "OUT",
    "const struct rigid_pose3d_quat *": "POSE3D_QUAT",
    "struct rigid_pose3d_quat *": "OUT",
    "const struct rigid_quaternion *": "QUATERNION",
    "struct rigid_quaternion *": "OUT",
    "const struct rigid_point3d *": "POINT",
    "struct rigid_point3d *": "OUT",
    "const struct rigid_pose3d_pdf_gaussian *": "PDF6",
    "struct rigid_pose3d_pdf_gaussian *": "OUT",
    "const struct rigid_pose3d_pdf_gaussian_inf *": "PDF6_INF",
    "struct rigid_pose3d_pdf_gaussian_inf *": "OUT",
    "const struct rigid_pose3d_quat_pdf_gaussian *": "PDF7",
    "struct rigid_pose3d_quat_pdf_gaussian *": "OUT",
    "const struct rigid_pose3d_quat_pdf_gaussian_inf *": "PDF7_INF",
    "struct rigid_pose3d_quat_pdf_gaussian_inf *": "OUT",
    "const struct rigid_point3d_pdf_gaussian *": "PDF3",
    "struct rigid_point3d_pdf_gaussian *": "OUT",
    "const struct rigid_pinhole *": "PINHOLE",
    "const struct rigid_sut_parameters *": "SUT",
    "const struct rigid_points *": "VIEW_IN",
    "const struct rigid_points_mut *": "VIEW_OUT",
    "double *": "OUT",
    "size_t *": "OUT",
    "const double *": "DOUBLES",
    "double": "DOUBLE",
    "int32_t": "FLAG",
    "size_t": "COUNT",
    "const char *": "TEXT_IN",
    "const struct rigid_stamped_pose *": "STAMPED",
    "int32_t *": "INT_OUT",
    "struct rigid_pose3d_average *": "ACC_INOUT",
    "const struct rigid_pose3d_average *": "ACC_IN",
    "char *": "TEXT_OUT",
}

# Parameters typed size_t that are not counts: the length of a text input
# and the size of a text buffer.
NAMED_KINDS = {("size_t", "len"): "TEXT_LEN", ("size_t", "size"): "TEXT_SIZE"}


def parse(header):
    text = open(header, encoding="utf-8").read()
    # Each declaration with the comment block just above it.
    decl = re.compile(
        r"((?:^[ \t]*(?://[^\n]*|/\*.*?\*/)[ \t]*\n)*)"
        r"(?:RIGID_MUST_USE\s+)?(rigid_status|const char \*)\s*(rigid_\w+)\s*\(([^)]*)\);",
        re.M | re.S,
    )
    out, handles = [], []
    for m in decl.finditer(text):
        doc = re.sub(r"^\s*(///?|/\*\*?|\*/?)", "", m.group(1), flags=re.M)
        doc = " ".join(doc.split())
        # The problem handle's exports (rigid_problem_*, rigid_solver_*) keep
        # a handle between calls: c_tests/problem_test.c drives them, and
        # checks the statuses each returned against their lists
        # (ABI_HANDLE_EXPORTS).
        if m.group(3).startswith(("rigid_problem_", "rigid_solver_")):
            handles.append((m.group(3), doc))
            continue
        params = []
        args = m.group(4).strip()
        if args and args != "void":
            for p in args.split(","):
                p = " ".join(p.split())
                pm = re.match(r"(.*?)\s*(\w+)$", p)
                ctype = pm.group(1).replace(" *", " *").strip()
                ctype = re.sub(r"\s*\*", " *", ctype)
                if ctype not in KINDS:
                    sys.exit(f"{m.group(3)}: unknown parameter type {ctype!r}")
                params.append((ctype, pm.group(2)))
        out.append((m.group(3), m.group(2), params, doc))
    return out, handles


def kind(ctype, name):
    return NAMED_KINDS.get((ctype, name), KINDS[ctype])


def statuses(name, doc, docs, seen=()):
    m = re.search(r"Statuses:\s*(.*)", doc)
    if not m:
        print(f"{name}: no 'Statuses:' in its documentation", file=sys.stderr)
        return set()
    text = m.group(1)
    found = set()
    ref = re.match(r"as `(rigid_\w+)`,?", text)
    if ref:
        if ref.group(1) in seen or ref.group(1) not in docs:
            sys.exit(f"{name}: bad reference {ref.group(1)}")
        found |= statuses(ref.group(1), docs[ref.group(1)], docs, seen + (name,))
        text = text[ref.end():]
    # Status names up to the end of the sentence that lists them, skipping
    # parenthesized remarks (which may contain full stops).
    depth, end = 0, len(text)
    for i, ch in enumerate(text):
        depth += ch == "("
        depth -= ch == ")"
        if ch == "." and depth == 0 and (i + 1 == len(text) or text[i + 1] == " "):
            end = i
            break
    listed = re.sub(r"\([^()]*\)", "", text[:end])
    for s in STATUSES:
        if re.search(rf"\b{s}\b", listed):
            found.add(s)
    return found


def main(header, out_path, handles_path=None):
    fns, handles = parse(header)
    docs = {n: d for n, _, _, d in fns} | dict(handles)
    lines = [
        "/* Generated by scripts/gen_abi_table.py from include/rigid.h; do not edit. */",
        "#include <rigid.h>",
        "",
        "enum abi_kind {",
        *[f"  ABI_{k}," for k in sorted(set(KINDS.values()) | set(NAMED_KINDS.values()))],
        "};",
        "",
        "typedef struct abi_param {",
        "  const char *ctype;",
        "  const char *name;",
        "  enum abi_kind kind;",
        "} abi_param;",
        "",
        "typedef struct abi_export {",
        "  const char *name;",
        "  int returns_status;",
        "  int nparams;",
        "  abi_param params[8];",
        "  unsigned documented; /* bit s: status s is listed */",
        "} abi_export;",
        "",
        "static const char *const ABI_STATUS_NAMES[] = {"
        + ", ".join(f'"{s}"' for s in STATUSES) + "};",
        "",
        "static const abi_export ABI_EXPORTS[] = {",
    ]
    for name, ret, params, doc in fns:
        is_status = ret == "rigid_status"
        bits = 0
        if is_status:
            for s in statuses(name, doc, docs):
                bits |= 1 << STATUSES.index(s)
        ps = ", ".join(f'{{"{t}", "{n}", ABI_{kind(t, n)}}}' for t, n in params) or "{0, 0, ABI_OUT}"
        lines.append(f'  {{"{name}", {int(is_status)}, {len(params)}, {{{ps}}}, 0x{bits:x}u}},')
    lines += [
        "};",
        "",
        f"#define ABI_N_EXPORTS {len(fns)}",
        "",
        "/* Calls export i with pointer p[k], integer u[k] or double d[k] for parameter k. */",
        "static int abi_call(int i, void *const *p, const unsigned long long *u, const double *d) {",
        "  switch (i) {",
    ]
    for i, (name, ret, params, _) in enumerate(fns):
        args = []
        for k, (t, n) in enumerate(params):
            pk = kind(t, n)
            if pk == "DOUBLE":
                args.append(f"d[{k}]")
            elif pk in ("FLAG", "COUNT", "TEXT_LEN", "TEXT_SIZE"):
                args.append(f"({t})u[{k}]")
            else:
                args.append(f"({t})p[{k}]")
        call = f"{name}({', '.join(args)})"
        if ret == "rigid_status":
            lines.append(f"  case {i}: return (int){call};")
        else:
            lines.append(f"  case {i}: return {call} == 0 ? -1 : 0;")
    lines += ["  }", "  return -2;", "}", ""]
    open(out_path, "w", encoding="utf-8").write("\n".join(lines))
    if handles_path:
        lines = [
            "/* Generated by scripts/gen_abi_table.py from include/rigid.h; do not edit. */",
            "static const char *const ABI_STATUS_NAMES[] = {" + ", ".join(f'"{s}"' for s in STATUSES) + "};",
            "",
        ]
        lines += [
            "/* The handle's exports and the statuses each documents (bit s: status s). */",
            "typedef struct abi_handle_export {",
            "  const char *name;",
            "  unsigned documented;",
            "} abi_handle_export;",
            "",
            "static const abi_handle_export ABI_HANDLE_EXPORTS[] = {",
        ]
        for name, doc in handles:
            bits = 0
            for st in statuses(name, doc, docs):
                bits |= 1 << STATUSES.index(st)
            lines.append(f'  {{"{name}", 0x{bits:x}u}},')
        lines += ["};", "", f"#define ABI_N_HANDLE_EXPORTS {len(handles)}", ""]
        open(handles_path, "w", encoding="utf-8").write("\n".join(lines))


if __name__ == "__main__":
    main(*sys.argv[1:4])
