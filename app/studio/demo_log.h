#pragma once
// Where the bundled demo log is: $PARKMAP_DEMO_LOG, next to an installed binary
// (<prefix>/share/parkmap/demo.log.gz), or in the source tree's resources/.
#include <string>

namespace parkmap::studio {

// `app_dir`: the directory of the running executable. Empty when no demo log is found.
std::string find_demo_log(const std::string& app_dir);

}  // namespace parkmap::studio
