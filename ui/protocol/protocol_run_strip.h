// Above the charts during (and after) a protocol run: the session timeline with the place now
// (block n of N, set, rep, the time left in the block and the session: ProtocolPlan::locate),
// and Skip rest (Ctrl+Shift+R), Skip set (Ctrl+Shift+N) and Stop session (Ctrl+Shift+X). The
// buttons post the skip to the engine thread (EngineBridge::requestProtocolSkip); the answer
// comes back as the bridge's notice, the new plan is drawn, and a refused skip shows its reason.
// Skip rest is enabled only in a rest. Hidden when the run has no protocol.
//
// UI thread only.
#pragma once

#include <QFrame>
#include <memory>

#include "engine/model/protocol.h"

class QAction;
class QLabel;
class QPushButton;

namespace kjosim::ui {

class ProtocolTimeline;
class RunController;

class ProtocolRunStrip : public QFrame {
  Q_OBJECT

 public:
  explicit ProtocolRunStrip(RunController* run, QWidget* parent = nullptr);
  /// The place, the timeline and the buttons for the bridge's state now (the frame timer).
  void refresh();

  ProtocolTimeline* timeline() const { return timeline_; }
  QLabel* placeLabel() const { return place_; }
  /// The last skip's answer ("Skipped the rest at 1:02", or why not).
  QLabel* noteLabel() const { return note_; }
  QPushButton* skipRestButton() const { return skip_rest_; }
  QPushButton* skipSetButton() const { return skip_set_; }
  QPushButton* stopSessionButton() const { return stop_session_; }
  QAction* skipRestAction() const { return skip_rest_action_; }
  QAction* skipSetAction() const { return skip_set_action_; }
  QAction* stopSessionAction() const { return stop_session_action_; }

 signals:
  /// A block of the timeline was clicked (the window zooms the charts to it).
  void blockClicked(int block);

 private:
  void skip(ProtocolSkip what);
  void onSkipped(const QString& reason, ProtocolSkip what, double at_s);

  RunController* run_;
  std::shared_ptr<const ProtocolPlan> plan_;  // the one drawn
  ProtocolTimeline* timeline_ = nullptr;
  QLabel* place_ = nullptr;
  QLabel* note_ = nullptr;
  QPushButton* skip_rest_ = nullptr;
  QPushButton* skip_set_ = nullptr;
  QPushButton* stop_session_ = nullptr;
  QAction* skip_rest_action_ = nullptr;
  QAction* skip_set_action_ = nullptr;
  QAction* stop_session_action_ = nullptr;
};

}  // namespace kjosim::ui
