#pragma once
// Splitting a text line into whitespace-separated fields and parsing numbers without copies
// (std::from_chars: locale-independent, no allocation). Used by every text log reader; and
// writing a number in the shortest form that reads back the same, for the CSV writers, or with
// fixed decimals, for the SVG ones.
#include <charconv>
#include <cmath>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace parkmap {

// Writes `v` in the shortest form that parses back to the same double (std::to_chars: independent
// of the stream's locale).
inline void write_shortest(std::ostream& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, r.ptr - buf);
}

// Fixed-point with `decimals` digits, independent of the C locale (the studio's Qt sets it); a
// value that rounds to zero is written as zero ("-0.00" reads oddly). For the SVG writers.
inline std::string fixed_decimals(double v, int decimals = 2) {
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, r.ptr);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

inline bool is_field_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Replaces `fields` with the fields of `line`. The views point into `line`.
inline void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  size_t i = 0;
  const size_t n = line.size();
  while (i < n) {
    while (i < n && is_field_space(line[i])) ++i;
    const size_t start = i;
    while (i < n && !is_field_space(line[i])) ++i;
    if (i > start) fields.emplace_back(line.data() + start, i - start);
  }
}

// Parses the whole field as a finite double ("1.5", "-2e-3", ".25", "+3"). False otherwise.
inline bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

// Parses the whole field as a base-10 integer.
inline bool parse_int(std::string_view s, long& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace parkmap
