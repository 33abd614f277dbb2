#include "core/io/log_open.h"

#include <filesystem>
#include <string_view>

#include "core/io/carmen_reader.h"
#include "core/io/dpslam_reader.h"
#include "core/io/line_reader.h"
#include "core/io/native_log_reader.h"
#include "core/io/text_fields.h"
#include "core/io/victoria_park_reader.h"

namespace parkmap {
namespace fs = std::filesystem;

namespace {

enum class TextLog { kCarmen, kDpslam };

bool is_carmen_message(std::string_view w) {
  return w == "ODOM" || w == "FLASER" || w == "ROBOTLASER1" || w == "PARAM" || w == "RLASER" ||
         w == "SYNC" || w == "TRUEPOS" || w == "ROBOTLASER2" || w.starts_with("RAWLASER");
}

// The start of a line for a message: binary bytes shown as '?'.
std::string printable(std::string_view s) {
  std::string out;
  for (char c : s) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

// Looks at the first lines that are not comments (the file may be gzip-compressed).
TextLog sniff_text_log(const std::string& path) {
  constexpr int kLinesToLook = 64;
  std::string first;  // for the message
  int64_t first_line = 0;
  try {
    LineReader lines(path);
    std::vector<std::string_view> f;
    for (int looked = 0; looked < kLinesToLook;) {
      auto line = lines.next();
      if (!line) break;
      split_fields(*line, f);
      if (f.empty() || f[0].front() == '#') continue;
      ++looked;
      if (is_carmen_message(f[0])) return TextLog::kCarmen;
      if (f[0] == "Odometry" || f[0] == "Laser") return TextLog::kDpslam;
      if (first.empty()) {
        first = printable(line->substr(0, 30));
        first_line = lines.line_number();
      }
    }
  } catch (const InputError&) {
    // A binary or corrupt file: no text format matches (reported below).
    if (first.empty()) first = "(not text)";
  }
  throw InputError(Diagnostic{
      path, first_line, -1,
      "unknown log format" +
          (first.empty() ? std::string(" (no data lines)") : ": '" + first + "...'") +
          "; expected a CARMEN log (ODOM / FLASER / ROBOTLASER1 / PARAM lines, plain or gzip), a "
          "DP-SLAM log (Odometry / Laser lines), the Victoria Park zip or folder, or a native LMS "
          "recording"});
}

}  // namespace

std::unique_ptr<ScanSource> open_log(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError("cannot open " + path + ": no such file or directory");
  if (is_victoria_park(path)) return std::make_unique<VictoriaParkReader>(path);
  if (fs::is_directory(path, ec)) {
    throw InputError(Diagnostic{
        path, 0, -1,
        "folder is not the Victoria Park data set (expected LASER.txt and DRS.txt in it)"});
  }

  // ---- Native LMS recording (owner: the serial engineer, core/io/native_log_*) ----
  // Sniffed by its first line, the format id; before the text formats below.
  if (is_native_log(path)) return std::make_unique<NativeLogReader>(path);
  // ---- end of native LMS recording ----

  switch (sniff_text_log(path)) {
    case TextLog::kCarmen:
      return std::make_unique<CarmenReader>(path);
    case TextLog::kDpslam:
      return std::make_unique<DpslamReader>(path);
  }
  return nullptr;
}

}  // namespace parkmap

namespace parkmap {

std::string log_format_name(const ScanSource& source) {
  if (dynamic_cast<const CarmenReader*>(&source) != nullptr) return "CARMEN";
  if (dynamic_cast<const DpslamReader*>(&source) != nullptr) return "DP-SLAM";
  if (dynamic_cast<const VictoriaParkReader*>(&source) != nullptr) return "Victoria Park";
  if (dynamic_cast<const NativeLogReader*>(&source) != nullptr) return "native LMS recording";
  return "unknown";
}

}  // namespace parkmap
