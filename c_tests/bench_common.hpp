// The timing loop shared by the side-by-side benches (c_tests/mrpt/bench_vs_mrpt.cpp,
// c_tests/dropin/bench_hpp.cpp): RING fixed-seed inputs cycled, ns per call.
#pragma once

#include <chrono>
#include <cstdlib>
#include <functional>

#include "rigid.h"

namespace bench {

constexpr int RING = 256, ROUNDS = 21;
inline volatile double sink;

// Every rigid call must succeed; the branch is predictable and costs nothing measurable.
inline void chk(rigid_status s) {
  if (s != RIGID_STATUS_OK) std::abort();
}

// One round of `iters` calls of f over the ring of inputs: ns per call.
inline double round_ns(const std::function<double(int)>& f, int iters) {
  double acc = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < iters; i++) acc += f(i & (RING - 1));
  auto t1 = std::chrono::steady_clock::now();
  sink = acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / iters;
}

}  // namespace bench
