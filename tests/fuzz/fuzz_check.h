// The one assertion the fuzz targets make: an invariant that a decoded input must hold.
// It aborts, which libFuzzer and the replay both report as a failure.
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition)                                    \
  do {                                                           \
    if (!(condition)) {                                          \
      std::fputs("fuzz check failed: " #condition "\n", stderr); \
      std::abort();                                              \
    }                                                            \
  } while (false)
