#include "app/studio/demo_log.h"

#include <cstdlib>
#include <filesystem>

namespace parkmap::studio {

std::string find_demo_log(const std::string& app_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("PARKMAP_DEMO_LOG"); env != nullptr && *env != '\0') {
    return env;
  }
  const fs::path candidates[] = {
      fs::path(app_dir) / ".." / "share" / "parkmap" / "demo.log.gz",
      fs::path(PARKMAP_RESOURCES_DIR) / "demo.log.gz",
  };
  for (const auto& p : candidates) {
    if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec).string();
  }
  return {};
}

}  // namespace parkmap::studio
