#pragma once
// What the CLI tests share: running `parkmap` in-process with its output captured, and reading
// a written file whole.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "app/cli/commands.h"

namespace parkmap::cli {

struct CliResult {
  int rc;
  std::string out, err;
};

// run_cli(argv) with stdout and stderr captured.
inline CliResult run_captured(const Argv& argv) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  return {rc, out.str(), err.str()};
}

// The file's bytes ("" when it cannot be read).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace parkmap::cli
