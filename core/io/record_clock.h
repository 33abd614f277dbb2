#pragma once
// Gives the records of a log strictly increasing times, using the log's own times where they
// can be trusted:
// - a time greater than the previous record's is used as it is;
// - a time earlier than the previous one (a clock glitch: Intel steps back 0.1-0.9 s four
//   times) gives this record previous + period_s; later records use their log times again;
// - a record without a time, or a time equal to the previous one (Orebro and Freiburg-campus
//   write 0 for every scan; CSAIL's times are rounded to 10^4 s) means the log's times carry
//   no information: every record from there on gets previous + period_s.
// Each made-up time is counted in ReadStats::synthesized_timestamps. The first record keeps its
// log time (0 when it has none).
//
// A log whose times are receive times (kBatchedReceiveTimes: parkmap's own live recordings)
// has equal times for another reason: the telegrams that arrived in one serial read share the
// read's time. There an equal time is made up for that record only (previous + period_s), like a
// step back, and the log's times are used again from the next greater one; taking it as "no
// information" would let every later record drift from its receive time by the difference
// between the scanner's real and nominal rates.
enum class EqualTimes { kNoInformation, kBatchedReceiveTimes };
#include <optional>

#include "core/io/diagnostic.h"

namespace parkmap {

class RecordClock {
 public:
  explicit RecordClock(double period_s, EqualTimes equal = EqualTimes::kNoInformation)
      : period_s_(period_s), equal_(equal) {}

  // The time to give a record whose log time is `log_time_s` (nullopt when the log has none).
  double stamp(std::optional<double> log_time_s, ReadStats& stats) {
    const bool unusable =
        !log_time_s || (equal_ == EqualTimes::kNoInformation && last_s_ && *log_time_s == *last_s_);
    if (unusable && !synthesizing_) {
      synthesizing_ = true;
      // Made-up times continue from the last time as anchor + k * period (no rounding drift
      // over long logs); a first record without a time gets 0.
      anchor_s_ = last_s_ ? *last_s_ : -period_s_;
    }
    if (synthesizing_) {
      ++stats.synthesized_timestamps;
      last_s_ = anchor_s_ + static_cast<double>(++steps_) * period_s_;
      return *last_s_;
    }
    if (!last_s_ || *log_time_s > *last_s_) {
      last_s_ = *log_time_s;
      return *last_s_;
    }
    ++stats.synthesized_timestamps;  // stepped back: this record only
    last_s_ = *last_s_ + period_s_;
    return *last_s_;
  }

 private:
  double period_s_;
  EqualTimes equal_;
  bool synthesizing_ = false;
  double anchor_s_ = 0.0;
  long steps_ = 0;
  std::optional<double> last_s_;
};

}  // namespace parkmap
