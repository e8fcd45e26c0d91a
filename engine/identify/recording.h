// A device recording to identify a plant from (docs/identification.md): time, knee angle and the
// applied motor current, read from the project's own run CSV or from any CSV with a header.
//
// The project's run CSV (a header with t_s, theta_rad and current_A) is recognised by its
// columns: the angle is theta_meas_rad when the file has it (what the device measured), else
// theta_rad, and the saturated / stop_contact flags are read when present. Any other CSV names
// its columns (RecordingColumns) and the angle's unit; the current is in A, time in s.
//
// Pure functions; reentrant, any thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/io.h"

namespace kjosim {

enum class AngleUnit { Radian, Degree };

/// Which columns hold what; empty = the run CSV's names (t_s, theta_meas_rad or theta_rad,
/// current_A). `theta_unit` is the unit of a named angle column (the run CSV's are radians).
struct RecordingColumns {
  std::string time;
  std::string theta;
  std::string current;
  std::optional<AngleUnit> theta_unit;  // unset: rad, or deg for a column named *_deg
};

struct Recording {
  std::string file;    // the path it was read from, for messages
  std::string sha256;  // lowercase hex SHA-256 of the file's bytes
  std::string time_column, theta_column, current_column;  // the columns read
  AngleUnit theta_unit = AngleUnit::Radian;               // what the angle column was read in
  std::vector<double> t_s;
  std::vector<double> theta_rad;
  std::vector<double> current_A;
  // The run CSV's flags, one per row; empty when the file has no such column.
  std::vector<std::uint8_t> saturated;
  std::vector<std::uint8_t> stop_contact;
};

/// Most rows a recording may hold (a 30-minute log at 1 kHz is 1.8 million).
inline constexpr std::size_t kMaxRecordingRows = 4000000;

/// Reads a recording from CSV text. On a problem (no header, a missing column, a field that is
/// not a finite number, time not increasing, too few rows) returns nullopt with problems that
/// name the line or the column. A missing column's problem says "the header has no column …
/// (it has: …)": how to name them is the caller's (`--columns` in the CLI, choices in the GUI).
std::optional<Recording> parseRecordingCsv(const std::string& text, const std::string& file,
                                           const RecordingColumns& columns, Problems& problems);
/// Reads the file (a regular file, at most 512 MiB) and fills `sha256`.
std::optional<Recording> loadRecording(const std::string& path, const RecordingColumns& columns,
                                       Problems& problems);
/// Lowercase hex SHA-256 of bytes (OpenSSL's libcrypto).
std::string sha256Hex(const std::string& bytes);

}  // namespace kjosim
