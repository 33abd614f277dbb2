// libFuzzer target: the Victoria Park reader and its TokenReader (core/io/victoria_park_reader.h).
// Built and run by scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(victoria_park_reader)
