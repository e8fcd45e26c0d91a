// CSV recording of a run (the columns of the signal table, engine/run/signals.h, in its order;
// docs/model.md §5; SI units, '.' decimals, shortest round-trip
// digits so the file is deterministic and exact). The recorder writes to "<path>.partial" and
// renames to <path> only on commit(), so an aborted or crashed run never leaves a file that looks
// complete. The .partial file is created exclusively (a planted link or file at that name is
// removed, never written through) and renamed only over a regular file. A character device or
// FIFO as <path> (/dev/null) is written directly, never replaced; a folder, a block device or a
// symbolic link to a file is refused (the rules of writeFileAtomically, engine/io/io.h). Rows are
// buffered and written in 256 KiB blocks; flush() forces them out (the GUI calls it at least once
// a second). One thread owns a recorder.
#pragma once

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "engine/run/signals.h"
#include "engine/run/simulator.h"

namespace kjosim {

namespace recorder_detail {
/// Appends v in its shortest round-trip form ('.' decimals, locale-free).
void appendNumber(std::string& out, double v);

constexpr bool inCsv(const SignalSpec& s, std::size_t regressor_size) {
  return (s.flags & kCsv) != 0 &&
         (s.regressor_column < 0 || static_cast<std::size_t>(s.regressor_column) < regressor_size);
}

template <const auto& table, std::size_t I>
void appendCell(std::string& out, const Sample& row, std::size_t regressor_size) {
  constexpr const SignalSpec& s = table[I];
  if constexpr ((s.flags & kCsv) != 0) {
    if constexpr (s.regressor_column >= 0) {
      if (static_cast<std::size_t>(s.regressor_column) >= regressor_size) return;
    }
    constexpr auto read = s.read;
    if constexpr ((s.flags & kBoolean) != 0) {
      out.push_back(read(row) != 0.0 ? '1' : '0');
    } else {
      appendNumber(out, read(row));
    }
    out.push_back(',');
  }
}

template <const auto& table, std::size_t... I>
void appendCells(std::string& out, const Sample& row, std::size_t regressor_size,
                 std::index_sequence<I...>) {
  (appendCell<table, I>(out, row, regressor_size), ...);
}
}  // namespace recorder_detail

/// The CSV header (with its newline) of table's columns for a regressor of regressor_size columns,
/// as header generation `generation` wrote it (-1: today's, every column). The table is
/// kSignals (signals.h) or one shaped like it (a test's table with an extra row).
template <const auto& table>
std::string csvHeaderOf(std::size_t regressor_size, int generation = -1) {
  std::string h;
  for (const SignalSpec& s : table) {
    if (!recorder_detail::inCsv(s, regressor_size)) continue;
    if (generation >= 0 && s.csv_generation > generation) continue;
    if (!h.empty()) h.push_back(',');
    h += s.column;
  }
  h.push_back('\n');
  return h;
}

/// True for the header line (with its newline) of a run recording of a 4 or 5 column regressor
/// written by any header generation of table (today's, or one before later columns were added).
template <const auto& table>
bool isRunCsvHeaderOf(const std::string& line) {
  int newest = 0;
  for (const SignalSpec& s : table) newest = std::max(newest, s.csv_generation);
  for (std::size_t size : {4, 5}) {
    for (int generation = 0; generation <= newest; ++generation) {
      if (line == csvHeaderOf<table>(size, generation)) return true;
    }
  }
  return false;
}

/// Appends one row of table's columns (with newline) to out: numbers in their shortest
/// round-trip form, kBoolean columns as one digit. Unrolled at compile time: each column is a
/// direct, inlinable read, as a hand-written row would be.
template <const auto& table>
void appendCsvRowOf(std::string& out, const Sample& row, std::size_t regressor_size) {
  recorder_detail::appendCells<table>(out, row, regressor_size,
                                      std::make_index_sequence<std::size(table)>{});
  out.back() = '\n';  // over the last column's comma
}

/// The CSV header of kSignals for a regressor of 4 or 5 columns.
std::string csvHeader(std::size_t regressor_size);

/// True for the header line (with its newline) of a run recording of a 4 or 5 column regressor,
/// today's or one of the generations before it: without tau_ext_Nm, and without the measured
/// columns theta_meas_rad, omega_meas_rad_s too.
bool isRunCsvHeader(const std::string& line);

/// Appends one row of kSignals (with newline) to out.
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
