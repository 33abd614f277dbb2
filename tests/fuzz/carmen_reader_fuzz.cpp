// libFuzzer target: the CARMEN reader (core/io/carmen_reader.h). Built and run by scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(carmen_reader)
