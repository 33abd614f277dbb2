#pragma once
// Options of parkmap-lms-sim: what the simulated scanner streams and which faults it injects.
// Rates are probabilities per telegram (corrupt, drop, garbage) or per request (nak).
#include <cstdint>
#include <string>

#include "core/sensor/lms_variant.h"

namespace parkmap::lms_sim {

enum class DisconnectMode {
  kPowerCycle,  // the scanner goes silent, then comes back as after power-on (9600, stopped)
  kUnplug,      // the port disappears (pty closed, link removed), then a new one appears
};

struct LmsSimOptions {
  lms::LmsVariant variant{180, 50};  // power-on variant (the host may change it)
  bool interlaced = false;           // send 0.5/0.25 deg scans as partial scans
  double corrupt_rate = 0.0;         // telegrams with one flipped bit
  double drop_rate = 0.0;            // telegrams not sent
  double garbage_rate = 0.0;         // telegrams preceded by 1..32 random bytes
  double nak_rate = 0.0;             // requests answered with NAK and ignored
  double disconnect_after_s = -1.0;  // seconds of streaming before a disconnect (< 0: never)
  double offline_s = 2.0;            // how long the scanner stays away
  DisconnectMode disconnect_mode = DisconnectMode::kPowerCycle;
  bool emulate_baud = true;  // on a pty: garble traffic when host and device rates differ
  bool loop = true;          // start the scans over at the end
  uint64_t seed = 1;
};

}  // namespace parkmap::lms_sim
