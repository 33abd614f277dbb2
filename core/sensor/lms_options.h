#pragma once
// Options of a live LMS 2xx connection (lms_connection.h). Times in seconds, rates in baud.
#include <string>

#include "core/geometry/field_spec.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap::lms {

struct LmsOptions {
  int baud = 38400;              // session rate after the handshake (9600, 19200, 38400, 500000)
  int angle_deg = 180;           // variant: scan angle 100 or 180
  int resolution_cdeg = 50;      // variant: 100, 50 or 25 hundredths of a degree
  bool units_mm = false;         // mm (8 m range) instead of cm (80 m range)
  double reply_timeout_s = 0.3;  // wait for a reply beyond the bytes' transfer time
  // A real LMS takes longer for some requests: entering installation mode (up to ~3 s) and
  // writing the configuration to its EEPROM (up to ~15 s); the reply wait is at least these.
  double install_timeout_s = 3.0;
  double config_write_timeout_s = 15.0;
  int retries = 3;                    // tries per request (NAK or timeout -> repeat)
  int probe_tries = 2;                // tries per baud rate while looking for the scanner
  double silence_timeout_s = 1.0;     // no telegram for this long while streaming -> reconnect
  double backoff_initial_s = 0.25;    // first wait before reconnecting, doubled per failure
  double backoff_max_s = 4.0;         // longest wait between reconnect attempts
  int connect_attempts = 0;           // attempts before the first stream; 0 = keep trying
  bool reopen_on_baud_switch = true;  // close and reopen the port at the new rate (some USB
                                      // adapters ignore a rate change on an open port)
  std::string password = kDefaultPassword;  // installation-mode password

  template <class V>
  void visit(V& v) {
    v("baud", baud, FieldSpec{9600, 500000, "baud", "session baud rate after the handshake"});
    v("angle_deg", angle_deg, FieldSpec{100, 180, "deg", "scan angle (100 or 180)"});
    v("resolution_cdeg", resolution_cdeg,
      FieldSpec{25, 100, "0.01 deg", "angular resolution (25, 50, 100)"});
    v("units_mm", units_mm, FieldSpec{0, 1, "", "measure in mm (8 m range) instead of cm (80 m)"});
    v("reply_timeout_s", reply_timeout_s,
      FieldSpec{0.01, 10.0, "s", "reply wait beyond transfer time"});
    v("install_timeout_s", install_timeout_s,
      FieldSpec{0.01, 60.0, "s", "reply wait for installation mode"});
    v("config_write_timeout_s", config_write_timeout_s,
      FieldSpec{0.01, 120.0, "s", "reply wait for a configuration write"});
    v("retries", retries, FieldSpec{1, 20, "", "tries per request"});
    v("probe_tries", probe_tries, FieldSpec{1, 20, "", "tries per baud rate when probing"});
    v("silence_timeout_s", silence_timeout_s,
      FieldSpec{0.05, 60.0, "s", "silence that triggers a reconnect"});
    v("backoff_initial_s", backoff_initial_s, FieldSpec{0.0, 60.0, "s", "first reconnect delay"});
    v("backoff_max_s", backoff_max_s, FieldSpec{0.0, 600.0, "s", "longest reconnect delay"});
    v("connect_attempts", connect_attempts,
      FieldSpec{0, 1000, "", "attempts before giving up (0 = forever)"});
    v("reopen_on_baud_switch", reopen_on_baud_switch,
      FieldSpec{0, 1, "", "reopen the port after a baud switch"});
  }
};

}  // namespace parkmap::lms
