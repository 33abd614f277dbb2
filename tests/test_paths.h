#pragma once
// Where tests find the project, the build tree and the shared real-data logs.
#include <string>

namespace parkmap::test {

inline std::string source_dir() { return PARKMAP_SOURCE_DIR; }
inline std::string binary_dir() { return PARKMAP_BINARY_DIR; }
inline std::string data_dir() { return PARKMAP_TEST_DATA_DIR; }
inline std::string data_file(const std::string& rel) { return data_dir() + "/" + rel; }

}  // namespace parkmap::test
