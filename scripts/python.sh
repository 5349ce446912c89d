#!/usr/bin/env bash
# The Python package (python/) in a fresh virtual environment: an sdist of
# python/ (setup.py copies the Rust crate into it), unpacked outside the
# repository and built into a wheel there (cargo builds librigid.a inside
# the build), the wheel's contents and platform tag checked (auditwheel),
# the wheel installed, then the pytest + hypothesis suite against it,
# beside scipy and pytransform3d (python/requirements-test.txt), and
# mypy --strict over the package.
#
#   scripts/python.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages python3 python3-venv python3-dev
export RIGID_CARGO_TARGET_DIR="${RIGID_CARGO_TARGET_DIR:-$PWD/target}"
venv=build/python-venv
rm -rf "$venv" build/python-wheel build/python-sdist
python3 -m venv "$venv"
pip=("$venv/bin/pip" install -q --disable-pip-version-check)
"${pip[@]}" build auditwheel patchelf
"$venv/bin/python" -m build -q --sdist -o build/python-sdist python > /dev/null
sdist="$(ls build/python-sdist/rigid-*.tar.gz)"
unpacked="$(mktemp -d)"
trap 'rm -rf "$unpacked"' EXIT
tar -xzf "$sdist" -C "$unpacked"
"$venv/bin/pip" wheel -q --disable-pip-version-check --no-deps -w build/python-wheel "$unpacked"/rigid-*/
raw="$(ls build/python-wheel/rigid-*.whl)"
# The manylinux tag the wheel satisfies (it links only glibc: librigid.a is
# inside the extension), given to it by auditwheel.
"$venv/bin/auditwheel" show "$raw" | tee build/python-wheel/auditwheel.txt
plat="$(grep -o 'manylinux_[0-9]*_[0-9]*_x86_64' build/python-wheel/auditwheel.txt | head -1)"
PATH="$PWD/$venv/bin:$PATH" "$venv/bin/auditwheel" repair --plat "$plat" -w build/python-wheel/repaired "$raw"
wheel="$(ls build/python-wheel/repaired/rigid-*.whl)"
python3 - "$wheel" <<'PY'
import sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
assert any(n.startswith("rigid/_ffi") and n.endswith(".so") for n in names), names
assert any(n.startswith("rigid/_native") and n.endswith(".so") for n in names), names
assert "rigid/py.typed" in names and "rigid/_ffi.pyi" in names, names
print("wheel:", sys.argv[1], len(names), "files")
PY
"${pip[@]}" "$wheel"
"${pip[@]}" -r python/requirements-test.txt
# From the repository root, so that `import rigid` is the installed package.
"$venv/bin/python" -c "import rigid; print(rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3) + rigid.Pose3D(0, 0, 1))"
# One version: the package's metadata and the library's are Cargo.toml's.
source scripts/lib/version.sh
"$venv/bin/python" - "$(rigid_version)" <<'PY'
import sys
from importlib.metadata import version
import rigid
assert version("rigid") == rigid.__version__ == sys.argv[1], (version("rigid"), rigid.__version__, sys.argv[1])
print("version:", sys.argv[1])
PY
"$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests
# The public API's static types: the package and python/tests/typecheck_api.py
# pass mypy --strict (the assert_types there fail where a type is Any or wrong).
(cd python && "../$venv/bin/mypy" --strict --no-incremental rigid tests/typecheck_api.py)
# The plotting example (python/examples/pose_graph_plot.py) on a generated sphere.
python3 scripts/gen_pose_graph.py sphere --poses 500 -o build/python-wheel/sphere500.g2o > /dev/null
"$venv/bin/python" python/examples/pose_graph_plot.py build/python-wheel/sphere500.g2o build/python-wheel/sphere500.png
