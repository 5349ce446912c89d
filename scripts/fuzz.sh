#!/usr/bin/env bash
# Coverage-guided fuzzing of the whole C ABI (fuzz/abi_fuzz.c) on the stable
# toolchain: librigid.a is built with rustc's SanitizerCoverage pass
# (`-C passes=sancov-module`, 8-bit counters, PC table, comparison tracing)
# plus overflow checks and debug assertions, and linked into Debian's clang
# libFuzzer with AddressSanitizer on the harness.
#
#   scripts/fuzz.sh [SECONDS] [CORPUS_DIR]
#   scripts/fuzz.sh --minimize
#
# SECONDS (default 120) bounds the ABI run, and a quarter of it (at least
# 20 s) the run of the least-squares handle on hostile files
# (fuzz/problem_fuzz.c); CORPUS_DIR (default: a scratch copy of fuzz/corpus)
# receives the ABI run's new inputs; `-merge=1` into fuzz/corpus keeps it
# small. Prints libFuzzer's final statistics; exits non-zero on a crash or a
# broken contract (the reproducer is written to build/fuzz/).
# --minimize rewrites fuzz/corpus as the smallest subset that keeps its
# coverage (libFuzzer's -merge=1) and prints the counts before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages clang-19 libclang-rt-19-dev libfuzzer-19-dev python3
minimize=0
if [ "${1:-}" = "--minimize" ]; then
  minimize=1
  shift
fi
seconds="${1:-120}"
out=build/fuzz
mkdir -p "$out"
corpus="${2:-$out/corpus}"
if [ -z "${2:-}" ]; then
  rm -rf "$corpus"
  mkdir -p "$corpus"
  cp fuzz/corpus/* "$corpus"/ 2>/dev/null || true
fi

# The flags go to rigid's crate alone (`cargo rustc -- …`), built at
# opt-level 1 with line tables on the dev profile's dependencies: those
# `cargo test` built (the same features: cbindgen, whose dependencies would
# change bitflags's and syn's, is in tools/header, not a dev-dependency).
# nalgebra's and faer's own code is neither instrumented nor optimized;
# their generics that rigid instantiates are compiled, optimized and covered
# in rigid. The static library alone (the cdylib would not link without the
# libFuzzer runtime).
sancov=(-C opt-level=1 -C debuginfo=line-tables-only
  -C passes=sancov-module -C llvm-args=-sanitizer-coverage-level=3
  -C llvm-args=-sanitizer-coverage-inline-8bit-counters -C llvm-args=-sanitizer-coverage-pc-table
  -C llvm-args=-sanitizer-coverage-trace-compares -C overflow-checks=on -C debug-assertions=on)
CARGO_INCREMENTAL=0 cargo rustc --locked --lib --crate-type staticlib -- "${sancov[@]}"
lib=target/debug/librigid.a
python3 scripts/gen_abi_table.py include/rigid.h "$out/abi_table.h"
clang-19 -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -Iinclude -I"$out" -Ic_tests fuzz/abi_fuzz.c "$lib" -lm -lpthread -ldl \
  -o "$out/abi_fuzz"
clang-19 -std=c99 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -Iinclude fuzz/problem_fuzz.c "$lib" -lm -lpthread -ldl -o "$out/problem_fuzz"

if [ "$minimize" = 1 ]; then
  # The ABI corpus (fuzz/problem_corpus holds three named seed files).
  merged="$out/merged"
  rm -rf "$merged"
  mkdir -p "$merged"
  before=$(ls fuzz/corpus | wc -l)
  "$out/abi_fuzz" -merge=1 -timeout=10 -rss_limit_mb=2048 "$merged" fuzz/corpus > "$out/merge.log" 2>&1
  rm -rf fuzz/corpus
  mv "$merged" fuzz/corpus
  echo "fuzz/corpus: $before inputs, $(ls fuzz/corpus | wc -l) after -merge=1 (commit the change)"
  exit 0
fi

"$out/abi_fuzz" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$out/" "$corpus"

# The least-squares handle on hostile files (fuzz/problem_fuzz.c): a quarter
# of the time, at least 20 s, from the seed files of fuzz/problem_corpus.
pcorpus="$out/problem_corpus"
rm -rf "$pcorpus"
mkdir -p "$pcorpus"
cp fuzz/problem_corpus/* "$pcorpus"/
"$out/problem_fuzz" -max_total_time="$(( seconds / 4 > 20 ? seconds / 4 : 20 ))" -print_final_stats=1 -timeout=10 \
  -rss_limit_mb=2048 -max_len=8192 -artifact_prefix="$out/problem-" "$pcorpus"
