#pragma once
// Writes a whole file atomically: to a temporary file in the same folder, closed and fsync'ed,
// then renamed over `path` (and the folder fsync'ed), so that even after a power loss `path`
// holds the old or the whole new content. A failure leaves any old file intact, removes the
// temporary file and throws IoError naming the path and the reason (an exception thrown by
// `write` propagates unchanged).
#include <functional>
#include <ostream>
#include <string>

namespace parkmap {

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace parkmap
