#pragma once
// Streams one entry of a zip archive (libzip, zip_fread): the Victoria Park data set is read
// straight from its zip without extracting it.
#include <memory>
#include <string>
#include <vector>

#include "core/io/byte_source.h"

namespace parkmap {

// The entry names of a zip archive. Throws IoError when `zip_path` cannot be opened,
// InputError when it is not a zip archive.
std::vector<std::string> zip_entry_names(const std::string& zip_path);

// Opens `entry` (exact name, or the last path component when the archive has a folder) of the
// archive. Each source owns its own archive handle, so several entries can be streamed at once.
// Throws IoError / InputError as above, and InputError naming the entry when it is missing.
std::unique_ptr<ByteSource> open_zip_entry(const std::string& zip_path, const std::string& entry);

}  // namespace parkmap
