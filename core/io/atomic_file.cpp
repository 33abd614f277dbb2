#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

// fsync() of a file or folder by name; false with errno set when it cannot be done. The
// temporary file is synced before the rename and its folder after it, so that after a power
// loss the path holds either the old or the whole new content, never an empty file.
bool sync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return ok;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  std::random_device rd;
  const std::string tmp = path + ".tmp" + std::to_string(rd() % 1000000);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw IoError("cannot write " + path + ": cannot create temporary file " + tmp + ": " +
                    std::strerror(errno));
    }
    try {
      write(out);
    } catch (...) {
      // A writer that fails half-way must not leave its temporary file behind.
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    out.close();  // close() flushes: a full disk shows here at the latest
    if (!out || !sync_path(tmp, O_RDONLY)) {
      const std::string why = std::strerror(errno);
      std::remove(tmp.c_str());
      throw IoError("cannot write " + path + ": " + why);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": rename failed: " + why);
  }
  // The new content is complete under its name; a failed folder sync only weakens durability
  // after a power loss, so it is not an error.
  sync_path(folder_of(path), O_RDONLY | O_DIRECTORY);
}

}  // namespace parkmap
