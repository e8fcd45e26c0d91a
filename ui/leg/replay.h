// Replay in the leg view (issue 25): what can be played back, and the clock that plays it.
//
// A replay source is a finished run's chart history (RunHistory, display units) with the
// scenario whose patient the leg view draws: the run just finished, a comparison, the worst case
// of a rehearsal (run again, headless: same scenario, same bits), or a recorded CSV read back
// (drawn with the patient of the setup shown: a CSV carries no profile). A replay never changes
// a run or a file.
//
// readRunRecording() and runIntoHistory() call no Qt and may run on any thread (the leg panel
// runs them as a BackgroundJob); ReplayClock is plain data for the UI thread.
#pragma once

#include <QString>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "engine/run/simulator.h"
#include "ui/run/run_history.h"

namespace kjosim::ui {

struct ReplaySource {
  /// Where it comes from: the run just finished and its comparisons are drawn on the charts
  /// already; a worst case or a recording is not (the window overlays it while it is replayed).
  enum class Kind { ThisRun, Comparison, WorstCase, Recording };
  Kind kind = Kind::ThisRun;
  bool onCharts() const { return kind == Kind::ThisRun || kind == Kind::Comparison; }
  QString label;  // what the panel names it: "This run", "Comparison: ITSMC, sign", a file name
  std::shared_ptr<const RunHistory> history;
  Scenario scenario;             // the patient and exercise drawn (a CSV: the setup shown)
  std::optional<double> stop_s;  // the emergency stop's time, if the run had one
};

/// A recording read back for replay may be this large (256 MiB: a run of about 15 min at 1 kHz
/// with every column); larger ones are refused with the reason, never read in part.
inline constexpr std::size_t kMaxReplayBytes = std::size_t{256} << 20;

/// A run recording (the CSV the GUI and `kjosim-cli run` write: a header of the signal table's
/// columns, any generation) as a history: every chart channel the file has, the rest 0; the
/// first row with emergency_stop = 1 gives *stop_s. Null with *error in words ("recording.csv,
/// line 12: 5 values where the header has 22 columns") for anything else: not a regular file,
/// too large, not a kjosim recording, a number that does not read, time going back.
/// `cancelled` is polled every few thousand rows (null: never).
std::shared_ptr<RunHistory> readRunRecording(const std::string& path, std::optional<double>* stop_s,
                                             std::string* error,
                                             const std::function<bool()>& cancelled = {});

/// Runs `scenario` to its end (a continuous one for its duration_s), headless, into a history
/// sized for it. Null when `cancelled` returned true. Throws std::invalid_argument for an invalid
/// scenario (checkScenario()).
std::shared_ptr<RunHistory> runIntoHistory(const Scenario& scenario,
                                           const std::function<bool()>& cancelled = {});

/// Replay time: a position in [start, end] of the source, playing or paused, at a speed (1 =
/// real time). Plain data; the panel advances it from a frame timer with the wall time since the
/// last frame.
class ReplayClock {
 public:
  /// The span played; the time goes to its start, paused.
  void setSpan(double start_s, double end_s);
  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  /// Moves to t (clamped to the span); keeps playing or paused.
  void seek(double t_s);
  /// Plays from the current time; at the end, from the start again.
  void play();
  void pause() { playing_ = false; }
  bool playing() const { return playing_; }
  /// Simulated seconds per wall second, > 0.
  void setSpeed(double factor);
  double speed() const { return speed_; }
  /// While playing: moves on by wall_s × speed; at the end it stops there (paused).
  void advance(double wall_s);
  double time_s() const { return t_s_; }

 private:
  double start_s_ = 0.0, end_s_ = 0.0, t_s_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = false;
};

}  // namespace kjosim::ui
