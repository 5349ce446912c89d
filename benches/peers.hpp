// What the solver comparisons share (benches/pose_graph_peers.cpp,
// benches/ba_peers.cpp): wall time, peak RSS, a file's bytes, and a rigid
// call that must succeed.
#pragma once

#include <rigid.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace peers {

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline long peak_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

inline std::string slurp(const char* path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void check(rigid_status s, const char* what) {
  if (s != RIGID_STATUS_OK) {
    std::fprintf(stderr, "%s: %s\n", what, rigid_status_str(s));
    std::exit(1);
  }
}

}  // namespace peers
