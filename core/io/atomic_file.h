#pragma once
// Writes a whole file atomically: to a temporary file in the same folder, then rename. A
// failure leaves any old file intact and throws IoError naming the path and the reason.
#include <functional>
#include <ostream>
#include <string>

namespace parkmap {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace parkmap
