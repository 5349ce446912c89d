#!/usr/bin/env bash
# Counts instructions per call, MRPT 2.5.8 against rigid, for every row of
# bench_vs_mrpt (the batch rows aside): each side's loop runs once under
# callgrind (RIGID_BENCH_COUNT=<calls>), which counts the instructions it
# retires. A count does not move with the load of a shared machine, as the
# clock does; it is not a time (a division or a square root counts as one,
# a mispredicted branch as nothing), so read it beside docs/performance.md.
#   bash scripts/bench_count.sh                 # writes docs/instructions.md
#   bash scripts/bench_count.sh ROW_SUBSTRING   # prints the matching rows only
#   bash scripts/bench_count.sh --ab BASE_REV [ROW_SUBSTRING]
#                                               # this tree against BASE_REV
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake g++ libmrpt-poses-dev libeigen3-dev valgrind
calls=4096
if [ "${1:-}" = "--ab" ]; then
  base=${2:?usage: bench_count.sh --ab BASE_REV [ROW_SUBSTRING]}
  shift 2
  bash scripts/bench_regress.sh "$base" 0 > /dev/null  # builds both libraries and bench_ab
  rev=$(git rev-parse --verify "$base^{commit}")
  export RIGID_AB_BASE="$PWD/build/regress/target-$rev/release/librigid.so"
  export RIGID_AB_NEW="$PWD/target/release/librigid.so"
  prog=./build/bench/bench_ab
  cols="base,new"
else
  cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
  cmake --build build/bench --target bench_vs_mrpt -j "$(nproc)"
  prog=./build/bench/bench_vs_mrpt
  cols="mrpt,rigid"
fi
if [ -n "${1:-}" ]; then export RIGID_BENCH_ONLY="$1"; else unset RIGID_BENCH_ONLY; fi
dumps="$(mktemp -d)"
trap 'rm -rf "$dumps"' EXIT
RIGID_BENCH_COUNT=$calls valgrind --tool=callgrind --dump-line=no --callgrind-out-file="$dumps/cg" "$prog" > /dev/null 2> "$dumps/log" ||
  { cat "$dumps/log" >&2; exit 1; }
table="$(python3 - "$dumps" "$cols" <<'EOF'
import glob, os, re, sys
dumps, cols = sys.argv[1], sys.argv[2].split(",")
rows = {}
# Each client-request dump holds its trigger ("<side>:<operations>:<row>") and
# the instructions (Ir) counted since the last zeroing.
for f in sorted(glob.glob(os.path.join(dumps, "cg*")), key=lambda p: int(p.rsplit(".", 1)[-1]) if p[-1].isdigit() else 0):
    text = open(f, encoding="utf-8", errors="replace").read()
    m = re.search(r"^desc: Trigger: Client Request: (\w+):([0-9.]+):(.*)$", text, re.M)
    s = re.search(r"^(?:summary|totals): (\d+)", text, re.M)
    if not m or not s or m.group(1) not in cols:
        continue
    rows.setdefault(m.group(3), {})[m.group(1)] = int(s.group(1)) / float(m.group(2))
print(f"operation | {cols[0]} instructions | {cols[1]} instructions | ratio")
for op, r in rows.items():
    a, b = r.get(cols[0]), r.get(cols[1])
    if a and b:
        print(f"{op} | {a:.1f} | {b:.1f} | {b / a:.3f}")
EOF
)"
if [ -n "${RIGID_BENCH_ONLY:-}" ] || [ "$cols" = "base,new" ]; then
  echo "$table" | column -t -s '|' -o '|'
  exit 0
fi
cpu="$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
rows=$(($(echo "$table" | wc -l) - 1))
fewer=$(echo "$table" | tail -n +2 | awk -F' [|] ' '$4 < 1' | wc -l)
{
  echo "# Instructions per call against MRPT"
  echo
  echo "Written by \`bash scripts/bench_count.sh\` on $(date -u +%Y-%m-%d), commit"
  echo "\`$(git rev-parse --short HEAD)\`, $(uname -m) ($cpu), $(valgrind --version)."
  echo
  echo "The rows of [performance.md](performance.md), each side's loop of $calls calls"
  echo "(fewer for the slow rows, in proportion to their timed calls) run once under callgrind:"
  echo "instructions retired per operation, the loop and its"
  echo "\`std::function\` call included on both sides (about 10). ratio = rigid / MRPT,"
  echo "below 1 where rigid runs fewer: $fewer of $rows rows. Unlike the clock, a count"
  echo "is the same on a loaded machine; unlike a time, it weighs a division, a square"
  echo "root and a mispredicted branch as one instruction or none. It decides the"
  echo "rows of a few ns, where the clock's noise is larger than the difference."
  echo
  echo "| operation | MRPT | rigid | ratio |"
  echo "|---|---:|---:|---:|"
  echo "$table" | tail -n +2 | awk -F' [|] ' '{ printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }'
} > docs/instructions.md
echo "wrote docs/instructions.md ($fewer of $rows rows below 1)"
