#pragma once
// The first `scans` scans of a simulated preset drive (core/sim/presets.h), for the pipeline
// tests.
#include <cstdint>
#include <string>

#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap::test {

inline SimulatedRun short_run(const std::string& preset, uint64_t seed, int scans) {
  SimOptions o;
  o.scans = scans;
  return simulate(preset_layout(preset), o, seed);
}

}  // namespace parkmap::test
