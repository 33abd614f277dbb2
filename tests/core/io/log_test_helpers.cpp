#include "tests/core/io/log_test_helpers.h"

#include <zip.h>
#include <zlib.h>

#include <unistd.h>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace parkmap::test {

LogTempDir::LogTempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("parkmap-logtest-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

LogTempDir::~LogTempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_plain_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("test helper: cannot write " + path);
}

void write_gzip_file(const std::string& path, const std::string& bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("test helper: cannot write " + path);
  if (!bytes.empty() && gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) <= 0) {
    gzclose(f);
    throw std::runtime_error("test helper: gzwrite failed for " + path);
  }
  gzclose(f);
}

void write_zip_file(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& entries) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (z == nullptr) throw std::runtime_error("test helper: cannot create zip " + path);
  for (const auto& [name, content] : entries) {
    // libzip reads the buffer at zip_close: keep a copy alive until then (freep = 1). An empty
    // entry gets no buffer: libzip does not free a zero-length one (LeakSanitizer found it).
    void* copy = nullptr;
    if (!content.empty()) {
      copy = std::malloc(content.size());
      std::memcpy(copy, content.data(), content.size());
    }
    zip_source_t* src = zip_source_buffer(z, copy, content.size(), copy != nullptr ? 1 : 0);
    if (src == nullptr || zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE) < 0) {
      zip_discard(z);
      throw std::runtime_error("test helper: cannot add " + name + " to " + path);
    }
  }
  if (zip_close(z) != 0) throw std::runtime_error("test helper: cannot write zip " + path);
}

std::string read_binary_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace parkmap::test
