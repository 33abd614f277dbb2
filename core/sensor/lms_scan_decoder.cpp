#include "core/sensor/lms_scan_decoder.h"

#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

LmsScanDecoder::LmsScanDecoder(const LmsVariant& variant, uint8_t measuring_mode)
    : assembler_(variant), measuring_mode_(measuring_mode) {}

std::optional<LaserScan> LmsScanDecoder::on_telegram(const Telegram& t, double t_s,
                                                     std::string& error) {
  std::string ignored;
  switch (t.command()) {
    case kReplyMeasuredValues: {
      const auto m = parse_measured_values(t, error);
      if (!m) {
        ++rejected_;
        return std::nullopt;
      }
      error.clear();
      auto values = assembler_.add(*m, error);
      if (!values) {
        if (!error.empty()) ++rejected_;
        return std::nullopt;
      }
      ++scans_;
      return to_laser_scan(*values, assembler_.variant(), m->units, measuring_mode_, t_s);
    }
    case kCmdVariant | kReplyBit:
      if (const auto r = parse_variant_reply(t, ignored); r && r->accepted && r->variant.valid()) {
        assembler_.set_variant(r->variant);
      }
      return std::nullopt;
    case kCmdConfigRead | kReplyBit:
      if (const auto c = parse_config_reply(t, ignored)) measuring_mode_ = c->measuring_mode();
      return std::nullopt;
    case kCmdConfigWrite | kReplyBit:
      if (const auto c = parse_config_write_reply(t, ignored); c && c->accepted) {
        measuring_mode_ = c->config.measuring_mode();
      }
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

}  // namespace parkmap::lms
