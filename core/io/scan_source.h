#pragma once
// A stream of scan records from a log file, a simulator or a device. Not thread-safe.
#include <memory>
#include <optional>
#include <string>

#include "core/io/diagnostic.h"
#include "core/io/scan_record.h"
#include "core/landmark/landmark_kind.h"

namespace parkmap {

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  // The next record, or nullopt at the end. Malformed records are skipped and counted in
  // stats(); unrecoverable input throws InputError, unreadable files IoError.
  virtual std::optional<ScanRecord> next() = 0;
  virtual const ReadStats& stats() const = 0;
  // A short name for reports (usually the file name).
  virtual std::string name() const = 0;
  virtual LandmarkKind suggested_landmarks() const { return LandmarkKind::kVehicles; }
};

}  // namespace parkmap
