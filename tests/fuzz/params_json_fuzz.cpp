// libFuzzer target: the params JSON loader (core/io/params_json.h). Built and run by scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(params_json)
