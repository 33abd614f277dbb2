#pragma once
// Runs parkmap-studio for parsed options inside an existing QApplication: the interactive
// window, or a headless screenshot run that exits. Returns the process exit code.
#include <string>

#include "app/studio/studio_options.h"

namespace parkmap::studio {

// `app_dir`: the executable's folder (to find the bundled demo log).
int run_studio(const StudioOptions& options, const std::string& app_dir);

}  // namespace parkmap::studio
