#include "core/sensor/lms_variant.h"

#include <cmath>
#include <cstdio>

namespace parkmap::lms {

std::string LmsVariant::to_string() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dx%g", angle_deg, resolution_cdeg / 100.0);
  return buf;
}

std::optional<LmsVariant> LmsVariant::parse(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  try {
    size_t used = 0;
    const int angle = std::stoi(text.substr(0, x), &used);
    if (used != x) return std::nullopt;
    const std::string res_text = text.substr(x + 1);
    const double res = std::stod(res_text, &used);
    if (used != res_text.size()) return std::nullopt;
    LmsVariant v{angle, static_cast<int>(std::lround(res * 100.0))};
    if (!v.valid() || std::abs(res * 100.0 - v.resolution_cdeg) > 1e-6) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace parkmap::lms
