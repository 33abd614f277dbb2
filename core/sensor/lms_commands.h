#pragma once
// Request payloads the host sends and parsers of the scanner's replies (lms_protocol.h).
// Payloads exclude framing; wrap them with encode_telegram(kAddressToDevice, payload).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/sensor/lms_measurement.h"
#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_telegram.h"
#include "core/sensor/lms_variant.h"

namespace parkmap::lms {

// --- requests --------------------------------------------------------------------------------
std::vector<uint8_t> request_mode(uint8_t mode);  // 0x20 <mode>
std::vector<uint8_t> request_installation_mode(std::string_view password = kDefaultPassword);
std::vector<uint8_t> request_status();                            // 0x31
std::vector<uint8_t> request_variant(const LmsVariant& variant);  // 0x3B angle(2) res(2)
std::vector<uint8_t> request_config_read();                       // 0x74
struct LmsConfig;
std::vector<uint8_t> request_config_write(const LmsConfig& config);  // 0x77 + 34 bytes

// Mode byte of the baud switch (0x42 9600, 0x41 19200, 0x40 38400, 0x48 500000), or nullopt
// for a rate the LMS 2xx does not support.
std::optional<uint8_t> baud_mode(int baud);
// The inverse of baud_mode, or 0 when `mode` is not a baud switch.
int baud_of_mode(uint8_t mode);

// --- replies ---------------------------------------------------------------------------------
// Reply 0xA0 to 0x20: result 0x00 = change done, 0x01 = refused (wrong password),
// 0x02 = refused (fault in the scanner).
struct ModeReply {
  uint8_t result = 0;
  uint8_t status = 0;
};
std::optional<ModeReply> parse_mode_reply(const Telegram& t, std::string& error);

// Reply 0xB1 to 0x31: 152 data bytes. parkmap reads the software version (bytes 0-6, ASCII),
// the operating mode (byte 7) and the status (byte 8); the rest of the block (pollution
// values, field settings, ...) is kept raw.
inline constexpr size_t kStatusDataBytes = 152;
struct StatusReply {
  std::string software_version;  // e.g. "V02.10 "
  uint8_t operating_mode = 0;
  uint8_t device_status = 0;
  std::vector<uint8_t> block;  // all 152 bytes
  uint8_t status = 0;          // telegram status byte
};
std::optional<StatusReply> parse_status_reply(const Telegram& t, std::string& error);

// The 34-byte configuration block of 0x74/0x77 (LMS 2xx layout): bytes 0-1 blanking, 2 stop
// threshold, 3 peak threshold, 4 availability, 5 measuring mode, 6 measuring units (0 cm,
// 1 mm), 7.. field and evaluation settings. parkmap changes only bytes 5 and 6.
inline constexpr size_t kConfigBytes = 34;
struct LmsConfig {
  std::array<uint8_t, kConfigBytes> bytes{};
  uint8_t measuring_mode() const { return bytes[5]; }
  LmsUnits units() const { return bytes[6] == 1 ? LmsUnits::kMm : LmsUnits::kCm; }
  void set_measuring_mode(uint8_t m) { bytes[5] = m; }
  void set_units(LmsUnits u) { bytes[6] = static_cast<uint8_t>(u); }
  bool operator==(const LmsConfig&) const = default;
};
// Reply 0xF4 to 0x74: the configuration block.
std::optional<LmsConfig> parse_config_reply(const Telegram& t, std::string& error);
// Reply 0xF7 to 0x77: accepted flag (0x01) then the configuration now in use.
struct ConfigWriteReply {
  bool accepted = false;
  LmsConfig config;
  uint8_t status = 0;
};
std::optional<ConfigWriteReply> parse_config_write_reply(const Telegram& t, std::string& error);

// Reply 0xBB to 0x3B: accepted flag (0x01), angle (2 bytes), resolution (2 bytes).
struct VariantReply {
  bool accepted = false;
  LmsVariant variant;
  uint8_t status = 0;
};
std::optional<VariantReply> parse_variant_reply(const Telegram& t, std::string& error);

// Telegram status byte (last byte of every reply): bits 0-2 severity (0 no error, 1 info,
// 2 warning, 3 error, 4 fatal), bit 7 pollution.
inline int status_severity(uint8_t status) { return status & 0x07; }
inline bool status_pollution(uint8_t status) { return (status & 0x80) != 0; }

}  // namespace parkmap::lms
