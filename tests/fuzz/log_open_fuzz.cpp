// libFuzzer target: open_log's format sniffing and the log summary (core/io/log_open.h). Built and
// run by scripts/fuzz.
#include "tests/fuzz/fuzz_main.h"

PARKMAP_FUZZ_TARGET(log_open)
