// Keeps every item of a tool bar reachable on a narrow window (issue 8 item 2: at 1024 px the
// run time and the run-state badge fell off the screen). Whenever the bar is resized it picks
// the widest of these forms that fits:
//   0. as built (tool buttons with text beside the icon);
//   1. tool buttons of the bar's actions icon-only (their text stays in the tooltip; custom
//      widgets such as the STOP button keep their own style, so STOP stays labelled);
//   2. also hides the bar's caption labels marked with the property "compactHide" (e.g.
//      "Speed", "Duration": the combo and the spin box carry their own tooltip and suffix);
//   3. also drops the words of buttons marked "compactText" (the Continuous check box: its
//      accessible name and tooltip keep them); a longer language needs it at 1024 px.
// If even form 2 does not fit, Qt's own extension button (») takes the rest: nothing is lost.
//
// UI thread only; owned by (a child of) the tool bar.
#pragma once

#include <QObject>

class QToolBar;

namespace kjosim::ui {

class ToolBarFitter : public QObject {
  Q_OBJECT

 public:
  explicit ToolBarFitter(QToolBar* bar);
  static constexpr int kMostCompact = 3;
  /// The form in use (0 = full, kMostCompact = most compact).
  int level() const { return level_; }
  /// Re-evaluates the form for the bar's current width.
  void refit();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void apply(int level);
  int widthNeeded() const;
  QToolBar* bar_;
  int level_ = 0;
  bool fitting_ = false;
};

}  // namespace kjosim::ui
