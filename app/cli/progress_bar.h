#pragma once
// A progress bar for long CLI runs on a terminal: "[=====>     ]  45%  1234/2740 scans  2100
// scans/s" redrawn in place (at most every 100 ms), or "1234 scans  2100 scans/s" when the total
// is unknown (0). `unit` names what is counted ("scans", "trials"); update()'s `suffix` is drawn
// after the rate (e.g. "best 0.953"). A null stream draws nothing. Not thread-safe.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>

namespace parkmap::cli {

class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;

  ProgressBar(std::ostream* err, int64_t total, std::string unit = "scans")
      : err_(err), total_(total), unit_(std::move(unit)), start_(Clock::now()) {}

  // `final` draws regardless of the rate limit and ends the line.
  void update(int64_t done, bool final = false, const std::string& suffix = "") {
    if (!err_) return;
    const auto now = Clock::now();
    if (!final && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
    char line[200];
    const char* u = unit_.c_str();
    const char* per = rate < 10.0 ? "%.1f" : "%.0f";  // trials come a few per second
    char rate_text[32];
    std::snprintf(rate_text, sizeof rate_text, per, rate);
    if (total_ > 0) {
      constexpr int kWidth = 30;
      const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
      std::string bar(kWidth, ' ');
      const int filled = static_cast<int>(f * kWidth);
      std::fill(bar.begin(), bar.begin() + filled, '=');
      if (filled < kWidth) bar[static_cast<size_t>(filled)] = '>';
      std::snprintf(line, sizeof line, "\r[%s] %3d%%  %lld/%lld %s  %s %s/s", bar.c_str(),
                    static_cast<int>(f * 100.0), static_cast<long long>(done),
                    static_cast<long long>(total_), u, rate_text, u);
    } else {
      std::snprintf(line, sizeof line, "\r%lld %s  %s %s/s", static_cast<long long>(done), u,
                    rate_text, u);
    }
    *err_ << line << (suffix.empty() ? "" : "  ") << suffix << (final ? "\n" : "") << std::flush;
  }

 private:
  std::ostream* err_;
  int64_t total_;
  std::string unit_;
  Clock::time_point start_, last_{};
};

}  // namespace parkmap::cli
