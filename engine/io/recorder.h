// CSV recording of a run (docs/model.md §5 columns, SI units, '.' decimals, shortest round-trip
// digits so the file is deterministic and exact). The recorder writes to "<path>.partial" and
// renames to <path> only on commit(), so an aborted or crashed run never leaves a file that looks
// complete. The .partial file is created exclusively (a planted link or file at that name is
// removed, never written through) and renamed only over a regular file. A character device or
// FIFO as <path> (/dev/null) is written directly, never replaced; a folder, a block device or a
// symbolic link to a file is refused (the rules of writeFileAtomically, engine/io/io.h). Rows are
// buffered and written in 256 KiB blocks; flush() forces them out (the GUI calls it at least once
// a second). One thread owns a recorder.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "engine/run/simulator.h"

namespace kjosim {

/// The CSV header for a regressor of 4 or 5 columns.
std::string csvHeader(std::size_t regressor_size);

/// True for the header line (with its newline) of a run recording of a 4 or 5 column regressor,
/// today's or the one before the measured columns theta_meas_rad, omega_meas_rad_s were added.
bool isRunCsvHeader(const std::string& line);

/// Appends one row (with newline) to out.
void appendCsvRow(std::string& out, const Sample& row, std::size_t regressor_size);

class CsvRecorder {
 public:
  CsvRecorder(std::string path, std::size_t regressor_size);
  ~CsvRecorder();  // closes; an uncommitted file stays as <path>.partial
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  bool ok() const { return file_ != nullptr && error_.empty(); }
  const std::string& error() const { return error_; }
  void write(const Sample& row);
  /// Flushes, fsyncs, closes and renames <path>.partial to <path> (a device or FIFO: closes).
  bool commit();
  /// Flushes, closes and renames the partial file to <path><suffix>; returns that name. If
  /// something other than a regular file is there, the rows stay in partialPath(), returned. A
  /// device or FIFO target: returns <path>, where the rows went.
  std::string keepAs(const std::string& suffix);
  std::string partialPath() const { return path_ + ".partial"; }
  /// Writes buffered rows to the file and to the OS.
  void flush();

 private:
  bool close();
  std::string writtenPath() const { return direct_ ? path_ : partialPath(); }
  std::string path_;
  bool direct_ = false;  // <path> is a device or FIFO, written in place
  std::size_t regressor_size_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::string error_;
};

}  // namespace kjosim
