#include "core/sensor/lms_connection.h"

#include <algorithm>
#include <cstdio>

#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

const char* state_name(LmsState s) {
  switch (s) {
    case LmsState::kIdle:
      return "idle";
    case LmsState::kProbing:
      return "probing";
    case LmsState::kConfiguring:
      return "configuring";
    case LmsState::kSwitching:
      return "switching baud";
    case LmsState::kStarting:
      return "starting";
    case LmsState::kStreaming:
      return "streaming";
    case LmsState::kBackoff:
      return "waiting to reconnect";
    case LmsState::kFailed:
      return "failed";
    case LmsState::kStopped:
      return "stopped";
  }
  return "?";
}

const char* error_kind_name(LmsErrorKind kind) {
  switch (kind) {
    case LmsErrorKind::kNoSuchPort:
      return "no such port";
    case LmsErrorKind::kPermissionDenied:
      return "permission denied";
    case LmsErrorKind::kPortIo:
      return "port I/O error";
    case LmsErrorKind::kNoResponse:
      return "no response";
    case LmsErrorKind::kWrongDevice:
      return "wrong device";
    case LmsErrorKind::kBaudMismatch:
      return "baud mismatch";
    case LmsErrorKind::kRefused:
      return "refused";
    case LmsErrorKind::kTimeout:
      return "timeout";
    case LmsErrorKind::kSilence:
      return "silence";
  }
  return "?";
}

namespace {

std::string fmt_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace

LmsConnection::LmsConnection(LmsTransport& transport, LmsListener& listener,
                             const LmsOptions& options)
    : transport_(transport),
      listener_(listener),
      options_(options),
      target_variant_{options.angle_deg, options.resolution_cdeg},
      decoder_(kAddressFromDevice),
      scan_decoder_(target_variant_) {}

void LmsConnection::set_state(LmsState s, const std::string& message) {
  state_ = s;
  listener_.on_state(s, message);
}

void LmsConnection::start(double now_s) {
  if (!target_variant_.valid()) {
    fail(LmsErrorKind::kRefused,
         "variant " + target_variant_.to_string() + " does not exist " +
             "(180x1, 180x0.5, 100x1, 100x0.5, 100x0.25)",
         now_s);
    set_state(LmsState::kFailed, "invalid variant");
    return;
  }
  if (!baud_mode(options_.baud)) {
    fail(LmsErrorKind::kRefused,
         "an LMS 2xx cannot run at " + std::to_string(options_.baud) +
             " baud (9600, 19200, 38400 or 500000)",
         now_s);
    set_state(LmsState::kFailed, "invalid baud rate");
    return;
  }
  begin_attempt(now_s);
}

void LmsConnection::begin_attempt(double now_s) {
  ++stats_.attempts;
  ++attempts_since_stream_;
  probe_bauds_.clear();
  for (const int b : {last_good_baud_, kPowerOnBaud, options_.baud, 19200, 38400, 500000}) {
    if (b > 0 && std::find(probe_bauds_.begin(), probe_bauds_.end(), b) == probe_bauds_.end()) {
      probe_bauds_.push_back(b);
    }
  }
  probe_index_ = 0;
  probe_bytes_ = 0;
  probe_telegrams_ = 0;
  set_state(LmsState::kProbing, "looking for an LMS 2xx on " + transport_.name() + " at " +
                                    std::to_string(probe_bauds_[0]) + " baud");
  open_at(probe_bauds_[0], now_s);
  if (open_) send_step(Step::kProbe, now_s);
}

void LmsConnection::open_at(int baud, double now_s) {
  if (open_) transport_.close();
  open_ = false;
  TransportError e;
  if (!transport_.open(baud, e)) {
    fail(e.kind, e.message, now_s);
    return;
  }
  open_ = true;
  baud_ = baud;
  decoder_.reset();
  transport_.discard_input();
}

void LmsConnection::on_bytes(std::span<const uint8_t> bytes, double now_s) {
  if (!open_ || state_ == LmsState::kBackoff || state_ == LmsState::kFailed ||
      state_ == LmsState::kStopped || state_ == LmsState::kIdle) {
    return;
  }
  last_byte_s_ = now_s;
  flushed_since_bytes_ = false;
  if (state_ == LmsState::kProbing) probe_bytes_ += static_cast<int64_t>(bytes.size());
  std::vector<DecodedItem> items;
  decoder_.feed(bytes, items);
  handle_items(items, now_s);
}

void LmsConnection::handle_items(std::vector<DecodedItem>& items, double now_s) {
  stats_.crc_errors = decoder_.stats().crc_errors;
  stats_.garbage_bytes = decoder_.stats().garbage_bytes;
  for (auto& item : items) {
    // A failure inside this loop (e.g. wrong device) closes the port: drop the rest.
    if (!open_) return;
    if (item.kind == DecodedItem::Kind::kAck) continue;
    const bool awaiting = state_ != LmsState::kStreaming;
    if (item.kind == DecodedItem::Kind::kNak) {
      ++stats_.naks;
      if (!awaiting) continue;
      if (tries_ < (step_ == Step::kProbe ? options_.probe_tries : options_.retries)) {
        resend(now_s);
      } else {
        step_timed_out(now_s);
      }
      continue;
    }
    ++stats_.telegrams;
    last_telegram_s_ = now_s;
    if (state_ == LmsState::kProbing) ++probe_telegrams_;
    listener_.on_telegram(item.raw, now_s);
    const Telegram& t = item.telegram;
    if (t.command() == kReplyMeasuredValues) {
      // Values streaming before we asked for them (a scanner left running) are skipped.
      if (awaiting) continue;
      std::string error;
      if (auto scan = scan_decoder_.on_telegram(t, now_s, error)) {
        ++stats_.scans;
        listener_.on_scan(*scan);
      } else if (!error.empty()) {
        ++stats_.bad_scans;
      }
      continue;
    }
    std::string ignored;
    scan_decoder_.on_telegram(t, now_s, ignored);
    if (awaiting && t.command() == (step_request(step_)[0] | kReplyBit)) on_reply(t, now_s);
  }
}

void LmsConnection::fail(LmsErrorKind kind, const std::string& message, double now_s) {
  listener_.on_error(kind, message);
  if (open_) transport_.close();
  open_ = false;
  if (options_.connect_attempts > 0 && !ever_streamed_ &&
      attempts_since_stream_ >= options_.connect_attempts) {
    set_state(LmsState::kFailed, message);
    return;
  }
  backoff_s_ = backoff_s_ <= 0.0 ? options_.backoff_initial_s
                                 : std::min(2.0 * backoff_s_, options_.backoff_max_s);
  deadline_s_ = now_s + backoff_s_;
  set_state(LmsState::kBackoff, message + "; reconnecting in " + fmt_s(backoff_s_));
}

void LmsConnection::on_transport_error(const TransportError& error, double now_s) {
  if (!open_) return;
  fail(error.kind, error.message, now_s);
}

void LmsConnection::on_tick(double now_s) {
  switch (state_) {
    case LmsState::kBackoff:
      if (now_s >= deadline_s_) begin_attempt(now_s);
      return;
    case LmsState::kIdle:
    case LmsState::kFailed:
    case LmsState::kStopped:
      return;
    default:
      break;
  }
  // A quiet line with bytes still buffered: give up a candidate frame that cannot complete.
  if (!flushed_since_bytes_ && now_s - last_byte_s_ > 0.02 + transfer_s(32)) {
    flushed_since_bytes_ = true;
    std::vector<DecodedItem> items;
    decoder_.flush_idle(items);
    handle_items(items, now_s);
    if (!open_) return;
  }
  if (state_ == LmsState::kStreaming) {
    const double frame_s = transfer_s(kHeaderBytes + kMaxPayload + kCrcBytes);
    const double limit =
        std::max({options_.silence_timeout_s, 3.0 * frame_s, 3.0 / target_variant_.scan_rate_hz()});
    if (now_s - last_telegram_s_ > limit) {
      fail(LmsErrorKind::kSilence,
           "no data from " + transport_.name() + " for " + fmt_s(limit) +
               " (unplugged or powered off?)",
           now_s);
    }
    return;
  }
  if (now_s >= deadline_s_) step_timed_out(now_s);
}

void LmsConnection::stop(double now_s) {
  (void)now_s;
  if (open_ && state_ == LmsState::kStreaming) {
    TransportError ignored;
    transport_.write(encode_telegram(kAddressToDevice, request_mode(kModeStop)), ignored);
  }
  if (open_) transport_.close();
  open_ = false;
  set_state(LmsState::kStopped, "stopped");
}

}  // namespace parkmap::lms
