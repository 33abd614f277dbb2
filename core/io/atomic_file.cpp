#include "core/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "core/io/diagnostic.h"

namespace parkmap {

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
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      out.close();
      std::remove(tmp.c_str());
      throw IoError("cannot write " + path + ": " + why);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": rename failed: " + why);
  }
}

}  // namespace parkmap
