#include "core/sensor/lms_device.h"

#include "core/sensor/lms_protocol.h"
#include "core/sensor/lms_scan_assembler.h"

namespace parkmap::lms {

namespace {

constexpr uint8_t kReplyStatusOk = 0x00;

void push_le16(std::vector<uint8_t>& p, int v) {
  p.push_back(static_cast<uint8_t>(v & 0xFF));
  p.push_back(static_cast<uint8_t>((v >> 8) & 0xFF));
}

}  // namespace

LmsDevice::LmsDevice(const LmsDeviceSettings& settings)
    : settings_(settings), decoder_(kAddressToDevice) {
  power_cycle();
}

void LmsDevice::power_cycle() {
  decoder_.reset();
  baud_ = kPowerOnBaud;
  streaming_ = false;
  operating_mode_ = kModeStop;
  variant_ = settings_.variant;
  config_ = LmsConfig{};
  config_.set_measuring_mode(settings_.measuring_mode);
  config_.set_units(settings_.units);
}

LmsDeviceResponse LmsDevice::receive(std::span<const uint8_t> bytes) {
  LmsDeviceResponse out;
  std::vector<DecodedItem> items;
  const int64_t crc_before = decoder_.stats().crc_errors;
  decoder_.feed(bytes, items);
  // A corrupted request is answered with NAK, as the scanner does.
  for (int64_t i = crc_before; i < decoder_.stats().crc_errors; ++i) {
    out.bytes.push_back(kNak);
    ++naks_;
  }
  for (const auto& item : items) {
    if (item.kind != DecodedItem::Kind::kTelegram) continue;
    ++requests_;
    if (refuse_request && refuse_request(item.telegram)) {
      out.bytes.push_back(kNak);
      ++naks_;
      continue;
    }
    handle(item.telegram, out);
  }
  return out;
}

void LmsDevice::reply(std::vector<uint8_t> payload, LmsDeviceResponse& out) const {
  payload.push_back(kReplyStatusOk);
  out.bytes.push_back(kAck);
  const auto frame = encode_telegram(kAddressFromDevice, payload);
  out.bytes.insert(out.bytes.end(), frame.begin(), frame.end());
}

void LmsDevice::handle(const Telegram& request, LmsDeviceResponse& out) {
  const auto d = request.data();
  const uint8_t reply_cmd = static_cast<uint8_t>(request.command() | kReplyBit);
  switch (request.command()) {
    case kCmdSetMode: {
      if (d.empty()) break;
      const uint8_t mode = d[0];
      uint8_t result = 0x00;
      if (mode == kModeInstallation) {
        const std::string given(d.begin() + 1, d.end());
        if (given.size() != 8 || given.substr(0, settings_.password.size()) != settings_.password) {
          result = 0x01;  // wrong password
        } else {
          operating_mode_ = mode;
          streaming_ = false;
        }
      } else if (mode == kModeContinuous || mode == kModeStop) {
        operating_mode_ = mode;
        streaming_ = mode == kModeContinuous;
      } else if (const int b = baud_of_mode(mode); b > 0) {
        out.new_baud = b;
      } else {
        result = 0x02;
      }
      reply({reply_cmd, result}, out);
      if (out.new_baud) baud_ = *out.new_baud;
      return;
    }
    case kCmdStatus: {
      std::vector<uint8_t> p = {reply_cmd};
      std::string version = settings_.software_version;
      version.resize(7, ' ');
      p.insert(p.end(), version.begin(), version.end());
      p.push_back(operating_mode_);
      p.push_back(0x00);  // device status: ok
      p.resize(1 + kStatusDataBytes, 0x00);
      reply(std::move(p), out);
      return;
    }
    case kCmdVariant: {
      LmsVariant asked;
      bool accepted = false;
      if (d.size() == 4) {
        asked = {d[0] | (d[1] << 8), d[2] | (d[3] << 8)};
        accepted = asked.valid();
      }
      if (accepted) variant_ = asked;
      std::vector<uint8_t> p = {reply_cmd, static_cast<uint8_t>(accepted ? 0x01 : 0x00)};
      push_le16(p, variant_.angle_deg);
      push_le16(p, variant_.resolution_cdeg);
      reply(std::move(p), out);
      return;
    }
    case kCmdConfigRead: {
      std::vector<uint8_t> p = {reply_cmd};
      p.insert(p.end(), config_.bytes.begin(), config_.bytes.end());
      reply(std::move(p), out);
      return;
    }
    case kCmdConfigWrite: {
      // Configuration changes need installation mode; units must be cm or mm.
      bool accepted = operating_mode_ == kModeInstallation && d.size() == kConfigBytes && d[6] <= 1;
      if (accepted) std::copy(d.begin(), d.end(), config_.bytes.begin());
      std::vector<uint8_t> p = {reply_cmd, static_cast<uint8_t>(accepted ? 0x01 : 0x00)};
      p.insert(p.end(), config_.bytes.begin(), config_.bytes.end());
      reply(std::move(p), out);
      return;
    }
    default:
      break;
  }
  out.bytes.push_back(kNak);
  ++naks_;
}

std::vector<std::vector<uint8_t>> LmsDevice::scan_telegrams(const LaserScan& scan,
                                                            bool interlaced) const {
  const auto values = to_values(scan, variant_, config_.units(), config_.measuring_mode());
  std::vector<std::vector<uint8_t>> frames;
  for (auto& m : to_telegram_values(values, variant_, config_.units(), interlaced)) {
    m.status = kReplyStatusOk;
    frames.push_back(encode_telegram(kAddressFromDevice, build_measured_values_payload(m)));
  }
  return frames;
}

}  // namespace parkmap::lms
