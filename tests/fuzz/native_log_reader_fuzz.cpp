// libFuzzer target: the native LMS recording reader (core/io/native_log_reader.h). Built and run by
// scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(native_log_reader)
