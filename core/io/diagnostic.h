#pragma once
// Problems found while reading input: where (file, line or byte offset) and what was expected.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace parkmap {

struct Diagnostic {
  std::string file;
  int64_t line = 0;          // 1-based line number, 0 when not line-oriented
  int64_t byte_offset = -1;  // byte offset when the input is binary, -1 otherwise
  std::string message;       // what was found and what was expected

  std::string to_string() const {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (byte_offset >= 0) s += " @byte " + std::to_string(byte_offset);
    return s + ": " + message;
  }
};

// Bad input that cannot be skipped (exit code 2 in the CLI).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const Diagnostic& d) : std::runtime_error(d.to_string()), diagnostic(d) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  Diagnostic diagnostic;
};

// A file or device could not be opened, read or written (exit code 3 in the CLI).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Counts of what a reader read and skipped, with the first diagnostics kept for reporting.
struct ReadStats {
  int64_t lines = 0;
  int64_t records = 0;
  int64_t skipped = 0;
  int64_t ignored = 0;                 // well-formed lines of message types the reader does not use
  int64_t synthesized_timestamps = 0;  // records whose time the reader made up (none in the log,
                                       // or the log's times do not increase)
  std::vector<Diagnostic> diagnostics;  // at most kMaxKept are kept; `skipped` counts all
  static constexpr size_t kMaxKept = 100;

  void skip(Diagnostic d) {
    ++skipped;
    if (diagnostics.size() < kMaxKept) diagnostics.push_back(std::move(d));
  }
};

}  // namespace parkmap
