#include "core/sensor/lms_commands.h"

#include <algorithm>
#include <cstdio>

#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

namespace {

bool check_reply(const Telegram& t, uint8_t request, size_t min_data, const char* what,
                 std::string& error) {
  const uint8_t want = static_cast<uint8_t>(request | kReplyBit);
  if (t.command() != want) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "expected %s reply 0x%02X, got command 0x%02X", what, want,
                  t.command());
    error = buf;
    return false;
  }
  if (t.data().size() < min_data + 1) {
    error = std::string(what) + " reply has " + std::to_string(t.data().size()) +
            " data bytes, expected " + std::to_string(min_data + 1);
    return false;
  }
  return true;
}

uint16_t le16(std::span<const uint8_t> d, size_t i) {
  return static_cast<uint16_t>(d[i] | (d[i + 1] << 8));
}

void push_le16(std::vector<uint8_t>& p, int v) {
  p.push_back(static_cast<uint8_t>(v & 0xFF));
  p.push_back(static_cast<uint8_t>((v >> 8) & 0xFF));
}

}  // namespace

std::vector<uint8_t> request_mode(uint8_t mode) { return {kCmdSetMode, mode}; }

std::vector<uint8_t> request_installation_mode(std::string_view password) {
  // The password field is exactly 8 characters, padded with blanks.
  std::vector<uint8_t> p = {kCmdSetMode, kModeInstallation};
  for (size_t i = 0; i < 8; ++i) p.push_back(i < password.size() ? password[i] : ' ');
  return p;
}

std::vector<uint8_t> request_status() { return {kCmdStatus}; }

std::vector<uint8_t> request_variant(const LmsVariant& variant) {
  std::vector<uint8_t> p = {kCmdVariant};
  push_le16(p, variant.angle_deg);
  push_le16(p, variant.resolution_cdeg);
  return p;
}

std::vector<uint8_t> request_config_read() { return {kCmdConfigRead}; }

std::vector<uint8_t> request_config_write(const LmsConfig& config) {
  std::vector<uint8_t> p(1 + kConfigBytes);
  p[0] = kCmdConfigWrite;
  std::copy(config.bytes.begin(), config.bytes.end(), p.begin() + 1);
  return p;
}

std::optional<uint8_t> baud_mode(int baud) {
  switch (baud) {
    case 9600:
      return kModeBaud9600;
    case 19200:
      return kModeBaud19200;
    case 38400:
      return kModeBaud38400;
    case 500000:
      return kModeBaud500k;
    default:
      return std::nullopt;
  }
}

int baud_of_mode(uint8_t mode) {
  switch (mode) {
    case kModeBaud9600:
      return 9600;
    case kModeBaud19200:
      return 19200;
    case kModeBaud38400:
      return 38400;
    case kModeBaud500k:
      return 500000;
    default:
      return 0;
  }
}

std::optional<ModeReply> parse_mode_reply(const Telegram& t, std::string& error) {
  if (!check_reply(t, kCmdSetMode, 1, "operating-mode", error)) return std::nullopt;
  return ModeReply{t.data()[0], t.data().back()};
}

std::optional<StatusReply> parse_status_reply(const Telegram& t, std::string& error) {
  if (!check_reply(t, kCmdStatus, kStatusDataBytes, "status", error)) return std::nullopt;
  const auto d = t.data();
  StatusReply r;
  r.software_version.assign(d.begin(), d.begin() + 7);
  for (const char c : r.software_version) {
    if (c < 0x20 || c > 0x7E) {
      error = "status reply's software version is not ASCII text";
      return std::nullopt;
    }
  }
  r.operating_mode = d[7];
  r.device_status = d[8];
  r.block.assign(d.begin(), d.begin() + kStatusDataBytes);
  r.status = d.back();
  return r;
}

std::optional<LmsConfig> parse_config_reply(const Telegram& t, std::string& error) {
  if (!check_reply(t, kCmdConfigRead, kConfigBytes, "configuration", error)) return std::nullopt;
  LmsConfig c;
  std::copy_n(t.data().begin(), kConfigBytes, c.bytes.begin());
  return c;
}

std::optional<ConfigWriteReply> parse_config_write_reply(const Telegram& t, std::string& error) {
  if (!check_reply(t, kCmdConfigWrite, 1 + kConfigBytes, "configuration-write", error)) {
    return std::nullopt;
  }
  ConfigWriteReply r;
  r.accepted = t.data()[0] == 0x01;
  std::copy_n(t.data().begin() + 1, kConfigBytes, r.config.bytes.begin());
  r.status = t.data().back();
  return r;
}

std::optional<VariantReply> parse_variant_reply(const Telegram& t, std::string& error) {
  if (!check_reply(t, kCmdVariant, 5, "variant", error)) return std::nullopt;
  const auto d = t.data();
  VariantReply r;
  r.accepted = d[0] == 0x01;
  r.variant.angle_deg = le16(d, 1);
  r.variant.resolution_cdeg = le16(d, 3);
  r.status = d.back();
  return r;
}

}  // namespace parkmap::lms
