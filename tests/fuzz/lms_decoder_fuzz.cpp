// libFuzzer target: the LMS 2xx telegram decoder and scan decoder (core/sensor/lms_decoder.h,
// lms_scan_decoder.h). Built and run by scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(lms_decoder)
