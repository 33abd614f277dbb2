#pragma once
// Shared by the log reader tests: scratch folders and hand-made plain / gzip / zip files.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace parkmap::test {

// A fresh empty folder under the system temp dir, removed with its content on destruction.
class LogTempDir {
 public:
  LogTempDir();
  ~LogTempDir();
  LogTempDir(const LogTempDir&) = delete;
  LogTempDir& operator=(const LogTempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void write_plain_file(const std::string& path, const std::string& bytes);
void write_gzip_file(const std::string& path, const std::string& bytes);
// A zip archive of (entry name, content) pairs, deflate-compressed.
void write_zip_file(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& entries);
std::string read_binary_file(const std::string& path);

}  // namespace parkmap::test
