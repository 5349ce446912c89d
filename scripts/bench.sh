#!/usr/bin/env bash
# Times rigid against MRPT 2.5.8 side by side on the same fixed-seed inputs
# and writes docs/performance.md and docs/data/bench_vs_mrpt.csv:
#   1. bench_vs_mrpt (C++: both libraries called directly in one program, 21
#      alternating rounds per side, best round), the reference, ending with
#      `operation | MRPT ns | rigid ns | ratio`, batches of 1e6 points and
#      memcpy included (RIGID_BENCH_ONLY=<substring> runs the matching rows
#      and writes nothing);
#   2. bench_hpp: what rigid.hpp adds over the C function it calls, per class
#      (`operation | C ns | C++ ns | difference ns`);
#   3. with --criterion, cargo bench --bench core: criterion over the safe
#      Rust core, for Rust-side regressions.
# `--from FILE` writes the pages from a saved bench_vs_mrpt output instead of
# running it. Installs its Debian packages. Run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(mktemp)"
if [ "${1:-}" = "--from" ]; then
  cp "$2" "$out"
else
  source scripts/lib/packages.sh
  ensure_packages cmake g++ libmrpt-poses-dev libeigen3-dev
  cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
  cmake --build build/bench --target bench_vs_mrpt bench_hpp -j "$(nproc)"
  ./build/bench/bench_vs_mrpt | tee "$out"
  [ -n "${RIGID_BENCH_ONLY:-}" ] || ./build/bench/bench_hpp | tee -a "$out"
fi
if [ -z "${RIGID_BENCH_ONLY:-}" ]; then
  csv=docs/data/bench_vs_mrpt.csv
  {
    echo "operation,mrpt_ns,rigid_ns,ratio"
    sed -n '/^operation .*| *MRPT ns/,/^operation (rigid.hpp/p' "$out" | tail -n +2 | grep -v '^operation (rigid.hpp' |
      awk -F' *[|] *' 'NF == 4 { gsub(/"/, "\"\"", $1); printf "\"%s\",%s,%s,%s\n", $1, $2, $3, $4 }'
  } > "$csv"
  cpu="$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  rows=$(($(wc -l < "$csv") - 1))
  faster=$(awk -F, 'NR > 1 && $NF < 1' "$csv" | wc -l)
  {
    echo "# Performance against MRPT"
    echo
    echo "Written by \`bash scripts/bench.sh\` on $(date -u +%Y-%m-%d), commit"
    echo "\`$(git rev-parse --short HEAD)\`, $(uname -m) ($cpu, $(nproc) cores)."
    echo
    echo "One C++ program (\`c_tests/mrpt/bench_vs_mrpt.cpp\`) calls MRPT 2.5.8 from"
    echo "Debian and rigid through its C ABI on the same fixed-seed inputs, in"
    echo "alternating rounds (21 rounds of 10⁶ calls per side, 5·10⁴ for most"
    echo "Gaussian rows, best round; batches of 10⁶ points best of 15). ns per call;"
    echo "ratio = rigid / MRPT, below 1 where rigid is faster: $faster of $rows rows."
    echo "The same numbers are in \`docs/data/bench_vs_mrpt.csv\`, charted in"
    echo "\`docs/img/bench_ratios.svg\` by the docs build. On a shared machine a row"
    echo "moves by up to ±30 % between runs; compare two builds of rigid with"
    echo "\`bash scripts/bench_regress.sh REV\` instead (both in one process). The"
    echo "same rows as instructions per call, which the load does not move, are in"
    echo "[instructions.md](instructions.md) (\`bash scripts/bench_count.sh\`)."
    echo
    echo "Where rigid is slower, the row's function does more than MRPT's:"
    echo "it checks every input (NaN, a rotation that is one, a covariance that is"
    echo "symmetric PSD) and is right where MRPT is not (docs/deviations.md):"
    echo "\`CQuaternion::ln\` takes an atan2 where MRPT's acos loses digits,"
    echo "\`rpy_and_jacobian\` the half-angle formulas exact at gimbal lock, the 7D"
    echo "information form a pseudo-inverse where MRPT's inverse is NaN, the SO(3)"
    echo "\`jacob_dexpe_de\` the derivative at ω where MRPT's is the constant at 0."
    echo
    echo "![rigid / MRPT per row](img/bench_ratios.svg)"
    echo
    echo "| operation | MRPT ns | rigid ns | ratio |"
    echo "|---|---:|---:|---:|"
    sed -n '/^operation .*| *MRPT ns/,/^operation (rigid.hpp/p' "$out" | tail -n +2 | grep -v '^operation (rigid.hpp' |
      awk -F' *[|] *' 'NF == 4 { printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }'
    if grep -q '^operation (rigid.hpp' "$out"; then
      echo
      echo "## rigid.hpp over rigid.h"
      echo
      echo "The same operation through the C function and through its rigid.hpp"
      echo "member, alternating rounds, best round (\`c_tests/dropin/bench_hpp.cpp\`);"
      echo "on this machine a row moves by a few ns between runs."
      echo
      echo "| operation | C ns | C++ ns | difference ns |"
      echo "|---|---:|---:|---:|"
      sed -n '/^operation (rigid.hpp/,$p' "$out" | tail -n +2 |
        awk -F' *[|] *' 'NF == 4 { printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }'
    fi
  } > docs/performance.md
  echo "wrote docs/performance.md and $csv"
fi
rm -f "$out"
if [ "${1:-}" = "--criterion" ]; then
  cargo bench --bench core
fi
