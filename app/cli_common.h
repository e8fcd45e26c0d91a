// What every command of kjosim-cli shares before and around its work: the exit codes (kjosim's
// too), Ctrl-C turned into a cancel flag for the length of a long job, and the parsers of the
// options more than one command reads. Everything here is called on main()'s one thread; the
// flag of CancelOnInterrupt may be read from any thread (the tuner's and the study's workers).
#pragma once

#include <atomic>
#include <chrono>
#include <csignal>
#include <optional>
#include <string>

#include "engine/run/simulator.h"
#include "engine/schema/problem.h"

namespace kjosim::cli {

/// Exit codes of kjosim-cli and kjosim (their --help, man pages and docs say the same).
inline constexpr int kExitOk = 0;            // done (a study or run whatever its verdict)
inline constexpr int kExitNotWritten = 1;    // kjosim --report: the PDF could not be written
inline constexpr int kExitInvalid = 2;       // bad usage or invalid input; one line per problem
inline constexpr int kExitAborted = 3;       // run: the simulation aborted (NaN, divergence)
inline constexpr int kExitTargetMissed = 4;  // tune: the best set, written, misses a check
inline constexpr int kExitCancelled = 130;   // tune, study: Ctrl-C; the shell's "ended by SIGINT"

/// While it lives, SIGINT (Ctrl-C) sets flag() instead of ending the process; the handler in
/// place before it is put back when it goes out of scope. The flag is false at construction.
/// One at a time (the flag is the process's one); not copyable.
class CancelOnInterrupt {
 public:
  CancelOnInterrupt();
  ~CancelOnInterrupt();
  CancelOnInterrupt(const CancelOnInterrupt&) = delete;
  CancelOnInterrupt& operator=(const CancelOnInterrupt&) = delete;

  /// Set (lock-free) by the signal handler; for TuneOptions::cancel, StudyRunOptions::cancel.
  const std::atomic<bool>* flag() const;

 private:
  struct sigaction previous_ {};
};

/// A long job's progress on one terminal line of stderr, rewritten in place ("\r…"), at most 10
/// times a second; end() closes the line if one was shown. Disabled (e.g. stderr not a
/// terminal), it prints nothing. The thread that reports progress calls it, one call at a time.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  /// printf-style text of the line; shown when 100 ms have passed since the last one, or when
  /// `last` (the final count, so a finished job always shows its end).
  void show(bool last, const char* format, ...) __attribute__((format(printf, 3, 4)));
  /// Seconds since construction.
  double elapsed_s() const;
  void end();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

/// Writes each problem on its own line to stderr ("file: field: rule (got value)") and
/// returns kExitInvalid.
int reportProblems(const Problems& problems);

/// The whole of `text` read as a number (std::stod; no trailing characters), else nullopt.
std::optional<double> parseWholeNumber(const std::string& text);

/// --controller TOKEN of run and tune: the law of the table of laws (engine/control/control_law.h)
/// into scenario.controller.type. "" (not given) leaves it; an unknown token adds a problem
/// naming the tokens and returns false.
bool applyControllerOption(const std::string& token, Scenario& scenario, Problems& problems);

}  // namespace kjosim::cli
