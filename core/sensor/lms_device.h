#pragma once
// An emulated LMS 2xx: the scanner's side of the protocol as a pure byte machine, used by
// parkmap-lms-sim and by tests. It answers 0x20 (installation mode with password, continuous
// output, stop, baud switch), 0x31 status, 0x3B variant, 0x74/0x77 configuration, each with
// ACK then the reply; a request with a bad CRC or an unknown command gets NAK. Timing (scan
// rate, baud) is the caller's job. Not thread-safe.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/scan/laser_scan.h"
#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_decoder.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::lms {

struct LmsDeviceSettings {
  std::string software_version = "V02.30 ";  // 7 ASCII characters in the status reply
  std::string password = kDefaultPassword;
  LmsVariant variant{180, 50};  // after power-on
  LmsUnits units = LmsUnits::kCm;
  uint8_t measuring_mode = kMeasuringMode8m80mFieldsDazzle;
};

struct LmsDeviceResponse {
  std::vector<uint8_t> bytes;   // ACK/NAK and replies, to send at the current baud
  std::optional<int> new_baud;  // switch the line to this rate after sending `bytes`
};

class LmsDevice {
 public:
  explicit LmsDevice(const LmsDeviceSettings& settings = {});

  // Bytes from the host (any chunking) -> the device's answer.
  LmsDeviceResponse receive(std::span<const uint8_t> bytes);

  // The telegrams (framed) that continuous output sends for one scan: the scan resampled to
  // the current variant and units (lms_scan_assembler.h to_values), split into partial scans
  // when `interlaced`.
  std::vector<std::vector<uint8_t>> scan_telegrams(const LaserScan& scan, bool interlaced) const;

  // Back to the power-on state (9600 baud, stopped, power-on variant and configuration).
  void power_cycle();

  int baud() const { return baud_; }
  bool streaming() const { return streaming_; }
  const LmsVariant& variant() const { return variant_; }
  const LmsConfig& config() const { return config_; }
  uint8_t operating_mode() const { return operating_mode_; }
  int64_t requests() const { return requests_; }
  int64_t naks_sent() const { return naks_; }

  // Fault injection: when set and it returns true for a valid request, the device answers
  // NAK and ignores the request (the host must repeat it).
  std::function<bool(const Telegram&)> refuse_request;

 private:
  void handle(const Telegram& request, LmsDeviceResponse& out);
  void reply(std::vector<uint8_t> payload, LmsDeviceResponse& out) const;

  LmsDeviceSettings settings_;
  TelegramDecoder decoder_;
  int baud_ = kPowerOnBaud;
  bool streaming_ = false;
  uint8_t operating_mode_ = kModeStop;
  LmsVariant variant_;
  LmsConfig config_;
  int64_t requests_ = 0;
  int64_t naks_ = 0;
};

}  // namespace parkmap::lms
