// The handshake steps of LmsConnection: the request each step sends, what its reply means,
// and what a timeout means (lms_connection.h has the sequence).
#include "core/sensor/lms_connection.h"

#include <algorithm>

#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

namespace {

const char* step_name(int step) {
  static const char* names[] = {
      "stop output",         "status",  "installation mode", "configuration read",
      "configuration write", "variant", "baud switch",       "baud check",
      "continuous output"};
  return names[step];
}

// Reply bytes to wait for on top of the request itself: the longest reply (status, 152 data
// bytes) plus one maximal measured-values frame that may be in flight when we ask.
constexpr size_t kReplyAllowanceBytes = 1 + kHeaderBytes + 1 + kStatusDataBytes + 1 + kCrcBytes +
                                        kHeaderBytes + kMaxPayload + kCrcBytes;

}  // namespace

std::vector<uint8_t> LmsConnection::step_request(Step step) const {
  switch (step) {
    case Step::kProbe:
    case Step::kVerifyBaud:
      return request_mode(kModeStop);
    case Step::kStatus:
      return request_status();
    case Step::kInstall:
      return request_installation_mode(options_.password);
    case Step::kConfigRead:
      return request_config_read();
    case Step::kConfigWrite:
      return request_config_write(config_);
    case Step::kVariant:
      return request_variant(target_variant_);
    case Step::kSwitchBaud:
      return request_mode(*baud_mode(options_.baud));
    case Step::kStart:
      return request_mode(kModeContinuous);
  }
  return {};
}

void LmsConnection::send_step(Step step, double now_s) {
  step_ = step;
  tries_ = 0;
  resend(now_s);
}

void LmsConnection::resend(double now_s) {
  if (tries_ > 0) ++stats_.retries;
  ++tries_;
  const auto frame = encode_telegram(kAddressToDevice, step_request(step_));
  TransportError e;
  if (!transport_.write(frame, e)) {
    fail(e.kind, e.message, now_s);
    return;
  }
  double wait_s = options_.reply_timeout_s;
  if (step_ == Step::kInstall) wait_s = std::max(wait_s, options_.install_timeout_s);
  if (step_ == Step::kConfigWrite) wait_s = std::max(wait_s, options_.config_write_timeout_s);
  deadline_s_ = now_s + wait_s + transfer_s(frame.size() + kReplyAllowanceBytes);
}

void LmsConnection::on_reply(const Telegram& t, double now_s) {
  std::string error;
  const std::string port = transport_.name();
  switch (step_) {
    case Step::kProbe:
      if (!parse_mode_reply(t, error)) return;
      last_good_baud_ = baud_;
      set_state(LmsState::kConfiguring,
                "LMS answered on " + port + " at " + std::to_string(baud_) + " baud");
      send_step(Step::kStatus, now_s);
      return;
    case Step::kStatus: {
      const auto r = parse_status_reply(t, error);
      if (!r) {
        fail(LmsErrorKind::kWrongDevice,
             "the device on " + port + " is not an LMS 2xx: its status reply is wrong (" + error +
                 ")",
             now_s);
        return;
      }
      software_version_ = r->software_version;
      send_step(Step::kInstall, now_s);
      return;
    }
    case Step::kInstall: {
      const auto r = parse_mode_reply(t, error);
      if (!r) return;
      if (r->result != 0) {
        fail(LmsErrorKind::kRefused,
             "the LMS on " + port + " refused installation mode (wrong password?)", now_s);
        return;
      }
      send_step(Step::kConfigRead, now_s);
      return;
    }
    case Step::kConfigRead: {
      const auto c = parse_config_reply(t, error);
      if (!c) return;
      config_ = *c;
      if (c->units() == units() && range_mask(c->measuring_mode()) == 0x1FFF) {
        send_step(Step::kVariant, now_s);
        return;
      }
      config_.set_units(units());
      config_.set_measuring_mode(kMeasuringMode8m80mFieldsDazzle);
      send_step(Step::kConfigWrite, now_s);
      return;
    }
    case Step::kConfigWrite: {
      const auto r = parse_config_write_reply(t, error);
      if (!r) return;
      if (!r->accepted) {
        fail(LmsErrorKind::kRefused,
             std::string("the LMS on ") + port + " refused units " + units_name(units()), now_s);
        return;
      }
      send_step(Step::kVariant, now_s);
      return;
    }
    case Step::kVariant: {
      const auto r = parse_variant_reply(t, error);
      if (!r) return;
      if (!r->accepted || !(r->variant == target_variant_)) {
        fail(LmsErrorKind::kRefused,
             "the LMS on " + port + " refused variant " + target_variant_.to_string() +
                 " (it keeps " + r->variant.to_string() + ")",
             now_s);
        return;
      }
      if (baud_ == options_.baud) {
        set_state(LmsState::kStarting, "starting continuous output");
        send_step(Step::kStart, now_s);
      } else {
        set_state(LmsState::kSwitching, "switching to " + std::to_string(options_.baud) + " baud");
        send_step(Step::kSwitchBaud, now_s);
      }
      return;
    }
    case Step::kSwitchBaud: {
      const auto r = parse_mode_reply(t, error);
      if (!r) return;
      if (r->result != 0) {
        fail(LmsErrorKind::kRefused,
             "the LMS on " + port + " refused " + std::to_string(options_.baud) + " baud", now_s);
        return;
      }
      TransportError e;
      if (options_.reopen_on_baud_switch) {
        open_at(options_.baud, now_s);
        if (!open_) return;
      } else if (!transport_.set_baud(options_.baud, e)) {
        fail(LmsErrorKind::kBaudMismatch, e.message, now_s);
        return;
      } else {
        baud_ = options_.baud;
        decoder_.reset();
      }
      send_step(Step::kVerifyBaud, now_s);
      return;
    }
    case Step::kVerifyBaud:
      if (!parse_mode_reply(t, error)) return;
      last_good_baud_ = baud_;
      set_state(LmsState::kStarting, "starting continuous output");
      send_step(Step::kStart, now_s);
      return;
    case Step::kStart: {
      const auto r = parse_mode_reply(t, error);
      if (!r) return;
      if (r->result != 0) {
        fail(LmsErrorKind::kRefused, "the LMS on " + port + " refused continuous output", now_s);
        return;
      }
      go_streaming(now_s);
      return;
    }
  }
}

void LmsConnection::go_streaming(double now_s) {
  if (ever_streamed_) ++stats_.reconnects;
  ever_streamed_ = true;
  attempts_since_stream_ = 0;
  backoff_s_ = 0.0;
  last_telegram_s_ = now_s;
  set_state(LmsState::kStreaming, "streaming " + variant().to_string() + " in " +
                                      units_name(units()) + " at " + std::to_string(baud_) +
                                      " baud from " + transport_.name());
}

void LmsConnection::step_timed_out(double now_s) {
  const std::string port = transport_.name();
  if (step_ == Step::kProbe) {
    if (tries_ < options_.probe_tries) {
      resend(now_s);
      return;
    }
    if (++probe_index_ < probe_bauds_.size()) {
      const int next = probe_bauds_[probe_index_];
      TransportError e;
      if (!transport_.set_baud(next, e)) {
        fail(e.kind, e.message, now_s);
        return;
      }
      baud_ = next;
      decoder_.reset();
      transport_.discard_input();
      set_state(LmsState::kProbing, "no answer; trying " + std::to_string(next) + " baud");
      send_step(Step::kProbe, now_s);
      return;
    }
    std::string rates;
    for (const int b : probe_bauds_) rates += (rates.empty() ? "" : ", ") + std::to_string(b);
    if (probe_bytes_ > 0 && probe_telegrams_ == 0) {
      fail(LmsErrorKind::kWrongDevice,
           "bytes arrive on " + port + " but none is an LMS 2xx telegram at " + rates +
               " baud: wrong device, or a rate the serial adapter cannot do",
           now_s);
    } else {
      fail(LmsErrorKind::kNoResponse,
           "no answer from an LMS 2xx on " + port + " at " + rates +
               " baud: check power, cable and port",
           now_s);
    }
    return;
  }
  if (tries_ < options_.retries) {
    resend(now_s);
    return;
  }
  if (step_ == Step::kVerifyBaud) {
    fail(LmsErrorKind::kBaudMismatch,
         "the LMS accepted " + std::to_string(options_.baud) +
             " baud but is not heard at that "
             "rate on " +
             port + ": does the serial adapter support it?",
         now_s);
    return;
  }
  fail(LmsErrorKind::kTimeout,
       std::string("no reply to ") + step_name(static_cast<int>(step_)) + " from " + port +
           " after " + std::to_string(tries_) + " tries",
       now_s);
}

}  // namespace parkmap::lms
