#pragma once
// The libFuzzer entry point of one target of fuzz_targets.h. A broken invariant aborts with
// its message (libFuzzer then saves the input as crash-*); any exception other than the
// documented InputError / IoError (which the targets catch) escapes and aborts too.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_targets.h"

namespace parkmap::fuzz {

inline int run_one(void (*target)(Bytes), const uint8_t* data, size_t size) {
  try {
    target(Bytes(data, size));
  } catch (const CheckFailure& e) {
    std::fprintf(stderr, "parkmap fuzz: invariant broken: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace parkmap::fuzz

#define PARKMAP_FUZZ_TARGET(name)                                           \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
    return ::parkmap::fuzz::run_one(::parkmap::fuzz::name, data, size);     \
  }
