#pragma once
// The fuzz targets: each takes arbitrary bytes, runs one parser over them and checks the
// parser's documented contracts (fuzz_support.h check()). Bad input may only ever end in the
// documented way: records skipped and reported with file and line (or byte offset), or an
// InputError / IoError. Anything else (a crash, a sanitizer report, a broken invariant) is a
// bug. Used by the libFuzzer executables (*_fuzz.cpp) and by the regression test replaying
// tests/fuzz/corpus and tests/fuzz/regressions in the normal test suite.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/carmen_reader.h"
#include "core/io/log_open.h"
#include "core/io/log_summary.h"
#include "core/io/native_log_reader.h"
#include "core/io/params_json.h"
#include "core/io/text_fields.h"
#include "core/io/token_reader.h"
#include "core/io/victoria_park_reader.h"
#include "core/sensor/lms_decoder.h"
#include "core/sensor/lms_measurement.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_scan_decoder.h"
#include "tests/fuzz/fuzz_support.h"

namespace parkmap::fuzz {

// Every diagnostic names its file and a line or a byte offset; at most kMaxKept are kept.
inline void check_stats(const ReadStats& s) {
  check(s.diagnostics.size() <= ReadStats::kMaxKept, "more diagnostics kept than kMaxKept");
  check(s.skipped >= static_cast<int64_t>(s.diagnostics.size()), "skipped < diagnostics kept");
  for (const Diagnostic& d : s.diagnostics) {
    check(!d.file.empty(), "a diagnostic names no file");
    check(d.line > 0 || d.byte_offset >= 0, "a diagnostic has neither a line nor a byte offset");
    check(!d.message.empty(), "a diagnostic has no message");
  }
}

// A scan a reader returned: beams, validity flags and geometry consistent and finite.
inline void check_scan(const LaserScan& scan) {
  check(!scan.ranges_m.empty(), "a scan without beams");
  check(scan.valid.size() == scan.ranges_m.size(), "valid flags and ranges differ in size");
  check(std::isfinite(scan.t_s), "a scan time is not finite");
  check(std::isfinite(scan.angle_min_rad) && std::isfinite(scan.angle_increment_rad),
        "scan bearings are not finite");
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (scan.valid[i] != 0)
      check(std::isfinite(r) && r > 0.0f && r < scan.max_range_m, "a valid beam out of range");
  }
}

// Reads a whole source, checking each record; `increasing`: times must strictly increase
// (record_clock.h). Returns the records' times.
inline std::vector<double> read_all(ScanSource& source, bool increasing) {
  std::vector<double> times;
  double last = -std::numeric_limits<double>::infinity();
  while (auto rec = source.next()) {
    check_scan(rec->scan);
    if (increasing) check(rec->scan.t_s > last, "scan times do not increase (record_clock.h)");
    last = rec->scan.t_s;
    times.push_back(rec->scan.t_s);
  }
  check(source.stats().records == static_cast<int64_t>(times.size()),
        "stats().records differs from the records returned");
  check_stats(source.stats());
  return times;
}

// CARMEN text (plain or gzip) through a file, and the same bytes through a source that hands
// them out a few at a time: both must give the same records and skips.
inline void carmen_reader(Bytes data) {
  static ScratchFile file;
  const std::string_view text = as_text(data);
  std::vector<double> from_file;
  bool file_threw = false;
  int64_t file_skipped = 0;
  try {
    CarmenReader r(file.write(text));
    from_file = read_all(r, true);
    file_skipped = r.stats().skipped;
  } catch (const InputError&) {
    file_threw = true;
  }
  const bool gzip = data.size() >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  if (gzip) return;
  check(!file_threw, "plain text shorter than the line limit threw");
  CarmenReader chunked(std::make_unique<ChunkedMemorySource>(text, 1 + data.size() % 13));
  check(read_all(chunked, true) == from_file, "chunked reads give other records than one read");
  check(chunked.stats().skipped == file_skipped, "chunked reads skip other lines");
}

// Victoria Park LASER.txt and DRS.txt (split at the first NUL byte) in a folder, and LASER's
// bytes through TokenReader in small chunks, which must split exactly like split_fields.
inline void victoria_park_reader(Bytes data) {
  static ScratchDir dir;
  const std::string_view text = as_text(data);
  const size_t nul = text.find('\0');
  const std::string_view laser = text.substr(0, nul);
  const std::string_view drs = nul == std::string_view::npos ? "" : text.substr(nul + 1);

  std::vector<std::string_view> expected;
  split_fields(laser, expected);
  bool has_long_field = false;
  for (const auto f : expected)
    has_long_field = has_long_field || f.size() > TokenReader::kMaxTokenBytes;
  try {
    TokenReader tokens(std::make_unique<ChunkedMemorySource>(laser, 1 + data.size() % 11));
    size_t i = 0;
    while (auto t = tokens.next()) {
      check(i < expected.size() && *t == expected[i], "TokenReader splits unlike split_fields");
      check(tokens.offset() >= 0 &&
                laser.substr(static_cast<size_t>(tokens.offset()), t->size()) == *t,
            "TokenReader offset() does not point at its field");
      ++i;
    }
    check(i == expected.size(), "TokenReader lost fields");
  } catch (const InputError&) {
    check(has_long_field, "TokenReader threw without a field longer than kMaxTokenBytes");
  }

  dir.write("LASER.txt", laser);
  dir.write("DRS.txt", drs);
  try {
    VictoriaParkReader r(dir.path());
    read_all(r, true);
    check(r.drs_rows() >= 0, "negative DRS row count");
  } catch (const InputError&) {
    // Documented: a corrupt stream or an over-long field.
  }
}

// The native LMS recording: entries and scans.
inline void native_log_reader(Bytes data) {
  static ScratchFile file;
  const std::string& path = file.write(as_text(data));
  try {
    NativeLogReader entries(path);
    while (auto e = entries.next_entry()) {
      check(std::isfinite(e->t_s), "an entry time is not finite");
      check(e->line >= 2, "an entry before the format line");
      if (e->kind == NativeEntry::Kind::kTelegram) {
        lms::Telegram t;
        std::string error;
        check(lms::decode_single_telegram(e->bytes, t, error), "a telegram entry does not decode");
      }
    }
    check_stats(entries.stats());
    NativeLogReader scans(path);
    read_all(scans, true);
  } catch (const InputError&) {
    // Documented: not a native recording, or a corrupt stream.
  }
}

// LMS telegrams from the scanner (first byte: bit 0 picks the device side instead, bits 1-4
// the chunk size, bit 5 idle flushes between chunks). Without idle flushes the chunking must
// not matter; idle flushes at the end must consume everything.
inline void lms_decoder(Bytes data) {
  if (data.empty()) return;
  const uint8_t mode = data[0];
  const Bytes stream = data.subspan(1);
  const uint8_t address = (mode & 1) != 0 ? lms::kAddressToDevice : lms::kAddressFromDevice;
  const size_t chunk = 1 + ((mode >> 1) & 0x0F);
  const bool flush = (mode & 0x20) != 0;

  lms::TelegramDecoder chunked(address);
  std::vector<lms::DecodedItem> items;
  for (size_t at = 0; at < stream.size(); at += chunk) {
    chunked.feed(stream.subspan(at, std::min(chunk, stream.size() - at)), items);
    if (flush) chunked.flush_idle(items);
  }
  if (!flush) {
    lms::TelegramDecoder whole(address);
    std::vector<lms::DecodedItem> once;
    whole.feed(stream, once);
    check(once.size() == items.size(), "chunking changes the number of items decoded");
    for (size_t i = 0; i < once.size(); ++i) {
      check(once[i].kind == items[i].kind && once[i].raw == items[i].raw &&
                once[i].stream_offset == items[i].stream_offset,
            "chunking changes the items decoded");
    }
  }
  for (size_t guard = 0; chunked.buffered() > 0 && guard <= stream.size(); ++guard)
    chunked.flush_idle(items);
  check(chunked.buffered() == 0, "idle flushes leave bytes buffered");
  check(chunked.stats().bytes == static_cast<int64_t>(stream.size()), "stats().bytes is wrong");

  lms::LmsScanDecoder scans;
  int64_t last_offset = -1;
  for (const auto& item : items) {
    check(item.stream_offset > last_offset, "items out of stream order");
    check(item.stream_offset < static_cast<int64_t>(stream.size()), "item offset past the end");
    last_offset = item.stream_offset;
    if (item.kind != lms::DecodedItem::Kind::kTelegram) continue;
    check(item.telegram.address == address, "a telegram for another address");
    check(lms::encode_telegram(item.telegram) == item.raw, "a telegram does not re-encode");
    lms::Telegram single;
    std::string error;
    check(lms::decode_single_telegram(item.raw, single, error),
          "a frame the stream accepted fails alone");
    lms::parse_measured_values(item.telegram, error);
    error.clear();
    if (auto scan = scans.on_telegram(item.telegram, 0.0, error)) {
      check_scan(*scan);
      check(scan->size() == scans.variant().beam_count(),
            "a scan of another size than its variant");
    }
  }
}

// A params file; a loaded file's values are all within their documented ranges and survive a
// round trip.
inline void params_json(Bytes data) {
  static ScratchFile file;
  Params p;
  try {
    p = load_params_file(file.write(as_text(data)));
  } catch (const InputError&) {
    return;
  }
  const nlohmann::json j = params_to_json(p);
  for (const ParamInfo& info : describe_params(p)) {
    const auto dot = info.name.find('.');
    const nlohmann::json& v = j.at(info.name.substr(0, dot)).at(info.name.substr(dot + 1));
    if (v.is_number()) {
      const double x = v.get<double>();
      if (x < info.min || x > info.max)
        throw CheckFailure("loaded parameter " + info.name + " = " + v.dump() +
                           " is out of its range");
    }
  }
  std::vector<std::string> errors;
  const Params again = params_from_json(j, errors);
  check(errors.empty() && params_to_json(again) == j, "loaded params do not round-trip");
}

// Any file through open_log's sniffing and the summary `parkmap info` prints.
inline void log_open(Bytes data) {
  static ScratchFile file;
  try {
    auto source = open_log(file.write(as_text(data)));
    const LogSummary s = summarize_log(*source, log_format_name(*source));
    check(s.scans == s.stats.records, "the summary counts other scans than the reader");
    check_stats(s.stats);
  } catch (const InputError&) {
  } catch (const IoError&) {
  }
}

struct Target {
  const char* name;  // folder under tests/fuzz/corpus and tests/fuzz/regressions
  void (*run)(Bytes);
};

inline const std::vector<Target>& targets() {
  static const std::vector<Target> all = {{"carmen_reader", carmen_reader},
                                          {"victoria_park_reader", victoria_park_reader},
                                          {"native_log_reader", native_log_reader},
                                          {"lms_decoder", lms_decoder},
                                          {"params_json", params_json},
                                          {"log_open", log_open}};
  return all;
}

}  // namespace parkmap::fuzz
