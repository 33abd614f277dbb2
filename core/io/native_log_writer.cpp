#include "core/io/native_log_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/io/diagnostic.h"

namespace parkmap {

namespace {

std::string seconds(double t_s) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", t_s);
  return buf;
}

}  // namespace

NativeLogWriter::NativeLogWriter(const std::string& path)
    : path_(path), part_path_(path + ".part"), file_(std::make_unique<std::ofstream>()) {
  file_->open(part_path_, std::ios::binary | std::ios::trunc);
  if (!*file_) {
    throw IoError("cannot create " + part_path_ + ": " + std::strerror(errno));
  }
  out_ = file_.get();
  *out_ << kNativeLogMagic << "\n";
}

NativeLogWriter::NativeLogWriter(std::ostream& out) : out_(&out) {
  *out_ << kNativeLogMagic << "\n";
}

NativeLogWriter::~NativeLogWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Destructors must not throw; close() reports errors to callers that want them.
  }
}

void NativeLogWriter::comment(const std::string& text) {
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    *out_ << "# " << text.substr(start, end - start) << "\n";
    start = end + 1;
  }
}

void NativeLogWriter::session(double t_s, const NativeSession& s) {
  std::string port = s.port.empty() ? "-" : s.port;
  for (char& c : port) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  }
  *out_ << "SESSION " << seconds(t_s) << " variant=" << s.variant.to_string()
        << " units=" << lms::units_name(s.units) << " mode=" << static_cast<int>(s.measuring_mode)
        << " baud=" << s.baud << " port=" << port << "\n";
}

void NativeLogWriter::telegram(double t_s, std::span<const uint8_t> raw) {
  static const char* hex = "0123456789abcdef";
  std::string line = "LMS " + seconds(t_s) + " ";
  line.reserve(line.size() + 2 * raw.size() + 1);
  for (const uint8_t b : raw) {
    line.push_back(hex[b >> 4]);
    line.push_back(hex[b & 0x0F]);
  }
  line.push_back('\n');
  out_->write(line.data(), static_cast<std::streamsize>(line.size()));
  ++telegrams_;
}

void NativeLogWriter::odometry(double t_s, const Pose2& pose) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "ODOM %.6f %.6f %.6f %.6f\n", t_s, pose.x, pose.y, pose.theta);
  *out_ << buf;
  ++odometry_;
}

void NativeLogWriter::check() const {
  if (!*out_) {
    throw IoError("cannot write " + (part_path_.empty() ? std::string("native log") : part_path_) +
                  ": " + std::strerror(errno));
  }
}

void NativeLogWriter::flush() {
  out_->flush();
  check();
}

void NativeLogWriter::close() {
  if (closed_) return;
  closed_ = true;
  out_->flush();
  check();
  if (!file_) return;
  file_->close();
  if (!*file_) throw IoError("cannot close " + part_path_ + ": " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(part_path_, path_, ec);
  if (ec) throw IoError("cannot rename " + part_path_ + " to " + path_ + ": " + ec.message());
}

}  // namespace parkmap
