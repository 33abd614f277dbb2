#include "core/io/native_log_reader.h"

#include "core/io/text_fields.h"
#include "core/sensor/lms_telegram.h"

namespace parkmap {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool parse_hex(std::string_view s, std::vector<uint8_t>& out) {
  if (s.size() % 2 != 0) return false;
  out.resize(s.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) {
    const int hi = hex_digit(s[2 * i]), lo = hex_digit(s[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  return true;
}

std::string_view after(std::string_view field, std::string_view key) {
  return field.starts_with(key) ? field.substr(key.size()) : std::string_view();
}

}  // namespace

bool is_native_log(const std::string& path) {
  try {
    LineReader lines(path);
    const auto first = lines.next();
    return first && *first == kNativeLogMagic;
  } catch (const std::exception&) {
    return false;
  }
}

NativeLogReader::NativeLogReader(const std::string& path) : lines_(path) {
  const auto first = lines_.next();
  if (!first || *first != kNativeLogMagic) {
    throw InputError(Diagnostic{path, 1, -1,
                                std::string("not a native LMS recording: expected '") +
                                    kNativeLogMagic + "' on the first line"});
  }
  ++stats_.lines;
}

bool NativeLogReader::bad(const std::string& what) {
  stats_.skip(Diagnostic{lines_.name(), lines_.line_number(), -1, what});
  return false;
}

bool NativeLogReader::parse_session(NativeEntry& e) {
  NativeSession s;
  for (size_t i = 2; i < f_.size(); ++i) {
    const std::string_view field = f_[i];
    long n = 0;
    if (auto v = after(field, "variant="); !v.empty()) {
      const auto parsed = lms::LmsVariant::parse(std::string(v));
      if (!parsed)
        return bad("SESSION: bad variant '" + std::string(v) + "' (expected e.g. 180x0.5)");
      s.variant = *parsed;
    } else if (auto u = after(field, "units="); !u.empty()) {
      if (u != "cm" && u != "mm") return bad("SESSION: units must be cm or mm");
      s.units = u == "mm" ? lms::LmsUnits::kMm : lms::LmsUnits::kCm;
    } else if (auto m = after(field, "mode="); !m.empty()) {
      if (!parse_int(m, n) || n < 0 || n > 255) return bad("SESSION: mode must be 0..255");
      s.measuring_mode = static_cast<uint8_t>(n);
    } else if (auto b = after(field, "baud="); !b.empty()) {
      if (!parse_int(b, n)) return bad("SESSION: baud must be an integer");
      s.baud = static_cast<int>(n);
    } else if (auto p = after(field, "port="); !p.empty()) {
      s.port = std::string(p);
    }
  }
  e.session = s;
  return true;
}

std::optional<NativeEntry> NativeLogReader::next_entry() {
  while (auto line = lines_.next()) {
    ++stats_.lines;
    split_fields(*line, f_);
    if (f_.empty() || f_[0].front() == '#') continue;
    NativeEntry e;
    e.line = lines_.line_number();
    const std::string_view kind = f_[0];
    if (kind != "LMS" && kind != "ODOM" && kind != "SESSION") {
      bad("unknown record '" + std::string(kind.substr(0, 20)) +
          "' (expected LMS, ODOM or SESSION)");
      continue;
    }
    if (f_.size() < 2 || !parse_double(f_[1], e.t_s)) {
      bad(std::string(kind) + ": expected a time in seconds after the keyword");
      continue;
    }
    if (kind == "LMS") {
      e.kind = NativeEntry::Kind::kTelegram;
      lms::Telegram t;
      std::string error;
      if (f_.size() != 3 || !parse_hex(f_[2], e.bytes)) {
        bad("LMS: expected 'LMS t_s HEX' with an even number of hex digits");
        continue;
      }
      if (!lms::decode_single_telegram(e.bytes, t, error)) {
        bad("LMS: " + error);
        continue;
      }
    } else if (kind == "ODOM") {
      e.kind = NativeEntry::Kind::kOdometry;
      double x = 0, y = 0, th = 0;
      if (f_.size() != 5 || !parse_double(f_[2], x) || !parse_double(f_[3], y) ||
          !parse_double(f_[4], th)) {
        bad("ODOM: expected 'ODOM t_s x_m y_m theta_rad'");
        continue;
      }
      e.pose = Pose2(x, y, th);
    } else {
      e.kind = NativeEntry::Kind::kSession;
      if (!parse_session(e)) continue;
    }
    return e;
  }
  return std::nullopt;
}

std::optional<ScanRecord> NativeLogReader::next() {
  while (auto e = next_entry()) {
    switch (e->kind) {
      case NativeEntry::Kind::kSession:
        session_ = e->session;
        decoder_.set_variant(session_.variant);
        decoder_.set_measuring_mode(session_.measuring_mode);
        break;
      case NativeEntry::Kind::kOdometry:
        odometry_ = Odometry{e->t_s, e->pose};
        break;
      case NativeEntry::Kind::kTelegram: {
        lms::Telegram t;
        std::string error;
        lms::decode_single_telegram(e->bytes, t, error);
        auto scan = decoder_.on_telegram(t, e->t_s, error);
        if (!scan) {
          if (!error.empty()) bad("LMS: " + error);
          break;
        }
        ++stats_.records;
        ScanRecord rec;
        rec.scan = std::move(*scan);
        rec.scan.t_s = clock_.stamp(rec.scan.t_s, stats_);
        rec.odometry = odometry_;
        return rec;
      }
    }
  }
  return std::nullopt;
}

}  // namespace parkmap
