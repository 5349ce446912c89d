#!/usr/bin/env bash
# The docs build: redraws the pictures (docs/img/, from the committed data and
# a fresh run of singularity_sweep), checks the coverage table of MRPT's
# members against the headers (scripts/coverage.py), checks that every document refers only
# to files in the repository, and runs Doxygen over rigid.h, README.md and
# docs/ with every warning an error (HTML in build/docs/html).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages doxygen cmake g++ libmrpt-poses-dev libeigen3-dev python3 clang-19
source scripts/lib/version.sh
version=$(rigid_version)

# The pictures: matplotlib from a venv (docs/requirements.txt, pinned).
venv=build/docs-venv
if ! "$venv/bin/python" -c "import matplotlib" 2> /dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r docs/requirements.txt
fi
# The sweep in a tree of its own (the test command's other lane builds
# build/release meanwhile).
sweep=build/docs-sweep
cmake -S . -B "$sweep" -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
cmake --build "$sweep" --target singularity_sweep -j "$(nproc)" > /dev/null
"./$sweep/singularity_sweep" tests/data/singularity_reference.txt docs/data/singularity_errors.csv
mkdir -p docs/img
MPLCONFIGDIR="$PWD/build/docs-venv/mpl" "$venv/bin/python" scripts/docs/plot.py \
  docs/data/singularity_errors.csv docs/data/bench_vs_mrpt.csv docs/img
echo "ok    pictures: $(ls docs/img | tr '\n' ' ')"

# The coverage table of MRPT's members (docs/coverage.md) matches the headers and rigid.hpp.
python3 scripts/coverage.py --check
# Every row of the C mapping table names declared functions, each compared with MRPT.
python3 scripts/mapping_rows.py

# References: every relative link, and every backticked path into the tree.
missing=0
for doc in README.md docs/*.md; do
  dir=$(dirname "$doc")
  while IFS= read -r link; do
    target="${link%%#*}"
    [ -z "$target" ] && continue
    [ -e "$dir/$target" ] || { echo "FAIL  $doc links to $link, not in the repository"; missing=1; }
  done < <(grep -oE '\]\([^)]+\)' "$doc" | sed -E 's/^\]\(//; s/\)$//' | grep -vE '^[a-z]+:')
  while IFS= read -r path; do
    [ -e "$path" ] || { echo "FAIL  $doc names $path, not in the repository"; missing=1; }
  done < <(grep -oE '`(src|tests|docs|scripts|c_tests|cmake|include|fuzz|benches)/[^` ]+`' "$doc" | tr -d '`' |
           sed -E 's/[,.:;]$//' | grep -v '[*<{]')
done
[ "$missing" -eq 0 ] || exit 1
echo "ok    every link and path of README.md and docs/ is in the repository"

# Doxygen: the reference of the header and the pages; warnings fail it.
rm -rf build/docs
mkdir -p build/docs
RIGID_VERSION="$version" RIGID_DOCS_OUT="$PWD/build/docs" doxygen docs/Doxyfile
echo "ok    doxygen: build/docs/html/index.html, no warning"
