// The Leg tab (issue 25): the leg view (leg_view.h) with the touch buttons under it and the
// replay bar, in one of three modes.
//
//  - Setup: no run yet: the patient of the setup shown at the run's start angle, θd's ghost at
//    the exercise's start.
//  - Live: a run is active: the view shows every drained row's pose (the newest each frame) and
//    the charts' cursor, while the pointer hovers a chart, at that time. Touch is on: a drag of
//    the shank, "Spasm now" (flexor or extensor: the profile's spasm pulse), "Patient resists" /
//    "Patient helps" held down (a torque of the size set beside them, against or with the
//    exercise). The panel only says what the hand does (signals); the owner posts it to the
//    engine thread, which computes and records the torque (engine_bridge.h).
//  - Replay: a finished run, a comparison, the worst case of a rehearsal or a recorded CSV, with
//    a time slider, play/pause and a speed; its time is the charts' cursor (cursorTimeChanged()),
//    and hovering a chart moves the replay there. The worst case and a CSV are read on a worker
//    thread (BackgroundJob); nothing of the run or its files changes.
//
// UI thread only.
#pragma once

#include <QElapsedTimer>
#include <QList>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>

#include "engine/model/external_torque.h"
#include "ui/leg/leg_view.h"
#include "ui/leg/replay.h"
#include "ui/run/charts_panel.h"
#include "ui/widgets/worker_mailbox.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace kjosim::ui {

class LegPanel : public QWidget {
  Q_OBJECT

 public:
  enum class Mode { Setup, Live, Replay };
  /// Replay speeds offered, simulated seconds per wall second.
  static constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};

  explicit LegPanel(QWidget* parent = nullptr);
  ~LegPanel() override;

  LegView* view() const { return view_; }
  Mode mode() const { return mode_; }

  /// The setup shown (no run active): its patient at the start.
  void showSetup(const Scenario& scenario);
  /// A run of `scenario` started: Live, touch on.
  void startLive(const Scenario& scenario, const RunHistory* history);
  /// The rows drained this frame (the newest is shown unless a chart is hovered).
  void showLiveRows(const std::vector<Sample>& rows);
  /// An ended run turns touch off (a paused one keeps it: a push applies from the next step) and
  /// offers itself for replay ("This run", `history` borrowed from the run controller: valid
  /// until the next run starts, which ends the replay first).
  void endLive(const RunHistory* history, std::optional<double> stop_s);
  /// The run was reset (its history cleared): "This run" and its comparisons go, back to Setup.
  void forgetRun();
  /// The comparisons to offer for replay (the same patient and exercise as this run).
  void setComparisons(const QList<QPair<QString, std::shared_ptr<const RunHistory>>>& runs);
  /// Plays `source` back (Replay mode), from its start, paused.
  void replay(ReplaySource source);
  /// Runs `scenario` headless on a worker and replays it (the worst case of a rehearsal).
  void replayScenario(const Scenario& scenario, const QString& label);
  /// Reads a run recording on a worker and replays it with the patient of `setup`.
  void replayRecording(const QString& path, const Scenario& setup);
  /// A chart is hovered at t (nullopt: no longer): the pose there.
  void showChartTime(std::optional<double> t_s);
  /// Called once per frame (the window's frame timer): advances a playing replay.
  void frame();

  /// The source replayed when the charts do not draw it already (the worst case of a
  /// rehearsal, a recording): the window draws it over the charts, dashed like a comparison, so
  /// the cursor that follows the replay points at its own lines. None for This run and its
  /// comparisons, and while no replay is shown.
  std::optional<Overlay> chartOverlay() const;
  const ReplayClock& clock() const { return clock_; }
  const ReplaySource* replaySource() const;
  QPushButton* spasmButton() const { return spasm_; }
  QPushButton* resistButton() const { return resist_; }
  QPushButton* helpButton() const { return help_; }
  QComboBox* spasmKind() const { return spasm_kind_; }
  QDoubleSpinBox* effortSize() const { return effort_size_; }
  QSlider* slider() const { return slider_; }
  QPushButton* playButton() const { return play_; }
  QComboBox* sourceBox() const { return source_box_; }
  QLabel* statusLabel() const { return status_; }

 signals:
  void dragMoved(kjosim::SagittalPoint pointer_m);
  void dragReleased();
  void spasmRequested(bool flexor);
  void effortChanged(kjosim::Effort effort, double size_Nm);
  /// The replay's time moved (the charts show their cursor there); nullopt: no replay.
  void cursorTimeChanged(std::optional<double> t_s);
  /// "Open recording…" was pressed: the owner asks for a file and calls replayRecording().
  void openRecordingRequested();
  /// chartOverlay() changed.
  void chartOverlayChanged();

 private:
  /// What a load gives back (plain data: the worker calls no Qt); its label and scenario wait
  /// on the UI thread (pending_).
  struct Loaded {
    std::shared_ptr<RunHistory> history;
    std::optional<double> stop_s;
    std::string error;  // "": loaded
  };
  using Job = BackgroundJob<Nothing, Loaded>;

  void setMode(Mode mode);
  void setTouch(bool on);
  void showReplayTime(double t_s, bool from_charts = false);
  void chooseSource(int index);
  void addSource(ReplaySource source, bool select);
  /// Removes the sources of these kinds; the drop-down follows sources_.
  void dropSources(std::initializer_list<ReplaySource::Kind> kinds);
  void refillSourceBox(int select);
  void refreshReplayBar();
  void effortButton(Effort effort, bool down);
  void loadInBackground(const QString& what, ReplaySource pending, Job::Work work);

  LegView* view_ = nullptr;
  QPushButton* spasm_ = nullptr;
  QComboBox* spasm_kind_ = nullptr;
  QPushButton* resist_ = nullptr;
  QPushButton* help_ = nullptr;
  QDoubleSpinBox* effort_size_ = nullptr;
  QComboBox* source_box_ = nullptr;
  QPushButton* play_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QLabel* time_label_ = nullptr;
  QPushButton* open_csv_ = nullptr;
  QLabel* status_ = nullptr;

  Mode mode_ = Mode::Setup;
  LegScene scene_;
  Scenario live_scenario_;
  const RunHistory* live_history_ = nullptr;
  std::optional<Sample> live_row_;
  bool hovering_chart_ = false;
  Effort effort_ = Effort::None;
  QList<ReplaySource> sources_;  // the combo's entries, in its order: This run and its
                                 // comparisons first, then a worst case and a recording
  ReplayClock clock_;
  QElapsedTimer wall_;
  ReplaySource pending_;  // the label and scenario of the load running
  std::unique_ptr<Job> job_;
};

}  // namespace kjosim::ui
