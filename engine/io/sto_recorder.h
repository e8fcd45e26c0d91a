// A run exported as an OpenSim storage file (.sto, docs/protocols.md), so it opens in OpenSim's
// plotter: the header (version=1, nRows, nColumns, inDegrees=yes, endheader), then one
// tab-separated row a control step of time, knee_angle_r and knee_angle_r_desired in OpenSim's
// sign (knee_angle_r = -flexion, deg) and motor_current_A. Streamed in 256 KiB blocks through a
// FileWriter (engine/io/io.h): nothing appears under the name before commit(), never through a
// planted link, and memory stays bounded whatever the run's length. motion_io.h reads it back.
// One thread owns a recorder.
#pragma once

#include <string>

#include "engine/io/io.h"
#include "engine/run/simulator.h"

namespace kjosim {

class StoRecorder {
 public:
  /// `rows`: the rows the run will write (Simulation::plannedSteps()), the header's nRows.
  StoRecorder(std::string path, long long rows, const std::string& name);
  StoRecorder(const StoRecorder&) = delete;
  StoRecorder& operator=(const StoRecorder&) = delete;

  bool ok() const { return writer_.ok(); }
  const std::string& error() const { return error_.empty() ? writer_.error() : error_; }
  void write(const Sample& row);
  /// Writes the rest and renames into place; false with error() on a failed write or when the
  /// run wrote another number of rows than the header says (nothing is then left behind).
  bool commit();

 private:
  void flush();
  FileWriter writer_;
  std::string buffer_;
  std::string path_;
  long long rows_ = 0, written_ = 0;
  std::string error_;
};

}  // namespace kjosim
