// The C++ tests' check: CHECK(cond) prints the failed condition and counts
// it in `failures`, which the test returns as its exit status.
#ifndef RIGID_C_TESTS_CHECK_HPP
#define RIGID_C_TESTS_CHECK_HPP

#include <cstdio>

static int failures = 0;
#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) {                                                   \
      std::printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);    \
      failures++;                                                    \
    }                                                                \
  } while (0)

#endif
