// The window's two views of one session: Clinical (the default on a first start) and
// Engineering (every control-engineering chart and field). The View menu switches them, the
// settings file keeps the choice ("view/mode"), and a button in the menu bar's corner does the
// same in one click. Switching hides and shows; it never drops data, a setting or a run.
//
// Clinical: the knee angle, the error in degrees and the motor's effort in % of its limit beside
// the metrics in plain words; the Compare tab and the setup tabs' derived boxes (the Patient
// tab's plant J, B, A, τg, M; the Controller tab's Ts bound) are hidden. The Controller tab stays:
// it holds Tune for this patient, and its fields are the one click to the controller. Engineering:
// the six charts (s, ψ̂, torques), every metric, every tab and box. A request to show a hidden
// tab (its Alt+number, showTab("compare")) switches to Engineering first.
//
// UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include "ui/run/chart_table.h"

class QAction;
class QActionGroup;
class QMenu;
class QMenuBar;
class QPushButton;
class QTabWidget;
class QWidget;

namespace kjosim::ui {

class ChartsPanel;
class MetricsPanel;

class ViewModeSwitch : public QObject {
  Q_OBJECT

 public:
  struct Parts {
    QMenuBar* menu_bar = nullptr;  // its corner holds the one-click switch
    QTabWidget* tabs = nullptr;
    ChartsPanel* charts = nullptr;
    MetricsPanel* metrics = nullptr;
    QList<QWidget*> engineering_tabs;  // pages of `tabs` shown only in the engineering view
  };
  /// Applies the saved view (the clinical one when none is saved, or `remember` is false).
  /// `save`: a switch is written to the settings file.
  ViewModeSwitch(const Parts& parts, bool remember, bool save, QObject* parent);

  ChartView view() const { return view_; }
  void setView(ChartView view);
  /// The View menu's pair (checkable, exclusive): Ctrl+1 clinical, Ctrl+2 engineering.
  void addActions(QMenu* menu);
  QAction* clinicalAction() const { return clinical_; }
  QAction* engineeringAction() const { return engineering_; }
  /// Before showing the tab at `index`: a page the clinical view hides switches to Engineering.
  void revealTab(int index);

  /// The settings' word for a view, and back ("clinical", "engineering"; else clinical).
  static QString token(ChartView view);
  static ChartView fromToken(const QString& token);

 signals:
  void viewChanged(kjosim::ui::ChartView view);

 private:
  void apply();
  Parts parts_;
  bool save_ = false;
  ChartView view_ = ChartView::Clinical;
  QActionGroup* group_ = nullptr;
  QAction* clinical_ = nullptr;
  QAction* engineering_ = nullptr;
  QPushButton* toggle_ = nullptr;  // the menu bar's corner: "Engineering view" / "Clinical view"
};

}  // namespace kjosim::ui
