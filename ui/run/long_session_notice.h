// The warning for a long session with the paper's decaying pseudo-sign (issue 14, part 4).
//
// χ(t) = 1/(1 + tⁿ) of the pseudo-sign s/(|s| + χ(t)) (docs/model.md §2) decays, so in a session
// that runs until stopped the pseudo-sign becomes the plain sign and the motor current chatters
// more and more (the default scenario: 3.0 A/s over the first 20 s, 112 A/s over the last 60 s
// of 300 s). The notice is shown while the setup is such a session (run until stopped, a
// sliding-mode law with the pseudo-sign, no χ floor: chi_min = 0); during and after a run it
// shows the chattering of the first and of the latest 10 s, measured as the verdict does (the
// total variation of the applied current per second). Its button sets the χ floor to 0.01 rad/s
// by typing it into the Controller tab's field: before a run that is an ordinary edit (Edit >
// Undo takes it back), during a run a live change that is applied at once and recorded.
//
// UI thread only.
#pragma once

#include <QFrame>
#include <deque>
#include <optional>
#include <vector>

#include "engine/run/simulator.h"

class QLabel;
class QPushButton;

namespace kjosim::ui {

class ControllerPanel;
class RunController;
class ScenarioModel;

/// Chattering of the applied current over the first and over the latest `window_s` of a run:
/// the total variation per second, sum |i(n+1) - i(n)| / window, of the pairs of rows that start
/// in the window. Kept in 1 s buckets (bounded memory however long the run); the latest figure
/// moves once per simulated second. Plain C++, any thread that owns it.
class ChatteringWindows {
 public:
  explicit ChatteringWindows(int window_s = 10) : window_s_(window_s) {}
  void clear();
  /// The next row (times increasing; a time not after the last starts a new run).
  void add(double t_s, double current_A);
  /// Once the run has passed window_s: its first window_s.
  std::optional<double> first_A_per_s() const;
  /// The last window_s complete seconds, once there are that many.
  std::optional<double> latest_A_per_s() const;
  int window_s() const { return window_s_; }

 private:
  void closeBucket();
  int window_s_;
  bool any_ = false;
  double last_t_s_ = 0.0, last_i_A_ = 0.0;
  long long bucket_ = 0;             // index of the second being filled
  double bucket_variation_A_ = 0.0;  // its total variation so far
  std::deque<double> latest_;        // the last window_s closed seconds' variations
  double first_variation_A_ = 0.0;   // seconds 0 .. window_s - 1
  long long closed_ = 0;             // seconds closed so far
};

class LongSessionNotice : public QFrame {
  Q_OBJECT

 public:
  /// The χ floor the button sets, rad/s (a 300 s default session then chatters at 0.7 A/s).
  static constexpr double kFixChiMin = 0.01;
  /// Follows `model` (the setup) and `run` (its rows); the fix types into `controller`'s form.
  LongSessionNotice(ScenarioModel* model, RunController* run, ControllerPanel* controller,
                    QWidget* parent = nullptr);
  /// Whether a setup is a continuous session with the decaying pseudo-sign.
  static bool applies(const Scenario& scenario);
  QString text() const;
  QPushButton* fixButton() const { return fix_; }
  const ChatteringWindows& chattering() const { return windows_; }

 private:
  void updateText();
  void addRows(const std::vector<Sample>& rows);
  ScenarioModel* model_;
  ControllerPanel* controller_;
  QLabel* label_ = nullptr;
  QPushButton* fix_ = nullptr;
  ChatteringWindows windows_;
  QString shown_figures_;
};

}  // namespace kjosim::ui
