#!/usr/bin/env python3
"""Compiles and runs the code blocks of README.md and docs/*.md that are
marked as programs, exactly as written, against an installed rigid.

A fenced block right after a `<!-- file: NAME -->` line is written to NAME
(a path under it: `ring/main.cpp`) in a scratch folder of its document; a
fenced block right after `<!-- run -->` is run there, line by line, with
bash (-e, -o pipefail).
The installed rigid is found as a user's installed one would be:
pkg-config, CMake, the loader and PATH are pointed at PREFIX; `scripts/` of
the clone is linked into the scratch folder, as a block run from the
clone's root sees it.

Usage: doc_blocks.py PREFIX LIBDIR OUT_DIR
"""
import os
import pathlib
import re
import subprocess
import sys

MARK = re.compile(r"^<!-- (file: (?P<name>[\w./-]+)|run) -->$")


def blocks(text):
    """(kind, name, body) of every marked fenced block, in order."""
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = MARK.match(lines[i].strip())
        i += 1
        if not m:
            continue
        if i >= len(lines) or not lines[i].startswith("```"):
            raise SystemExit(f"a marker is not followed by a fenced block: {lines[i - 1]}")
        fence, body = lines[i][:3], []
        i += 1
        while i < len(lines) and not lines[i].startswith(fence):
            body.append(lines[i])
            i += 1
        i += 1
        yield ("file", m["name"], "\n".join(body) + "\n") if m["name"] else ("run", None, "\n".join(body) + "\n")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    prefix, libdir, out = (pathlib.Path(a).resolve() for a in sys.argv[1:])
    libdir = pathlib.Path(sys.argv[2])
    root = pathlib.Path(__file__).resolve().parent.parent
    env = dict(os.environ)
    lib = prefix / libdir
    env["PKG_CONFIG_PATH"] = str(lib / "pkgconfig")
    env["CMAKE_PREFIX_PATH"] = str(prefix)
    env["LD_LIBRARY_PATH"] = str(lib)
    env["PATH"] = f"{prefix / 'bin'}:{env.get('PATH', '')}"
    docs = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    total = 0
    for doc in docs:
        marked = list(blocks(doc.read_text()))
        if not marked:
            continue
        work = out / doc.stem
        work.mkdir(parents=True, exist_ok=True)
        # The blocks run as from a clone's root: its scripts are there.
        if not (work / "scripts").exists():
            (work / "scripts").symlink_to(root / "scripts")
        for kind, name, body in marked:
            if kind == "file":
                path = (work / name).resolve()
                if work.resolve() not in path.parents:
                    sys.exit(f"{doc.relative_to(root)}: file {name} is outside its scratch folder")
                path.parent.mkdir(parents=True, exist_ok=True)  # `ring/main.cpp` makes `ring/`
                path.write_text(body)
                continue
            r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", body], cwd=work, env=env,
                               capture_output=True, text=True)
            if r.returncode != 0:
                print(f"FAIL  {doc.relative_to(root)}: the run block\n{body}{r.stdout}{r.stderr}")
                sys.exit(1)
            last = (r.stdout.strip().splitlines() or [""])[-1]
            print(f"ok    {doc.relative_to(root)}: {body.splitlines()[0]} … → {last}")
            total += 1
    if total == 0:
        sys.exit("no marked code block found")


main()
