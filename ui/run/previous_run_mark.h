// Marks what the window shows of the last run as "from the previous setup — press Start" (the
// verdict banner greyed with those words first, every chart's title, the live metrics' status
// line) whenever the setup in the
// tabs differs from the one that run used, and clears the mark when an undo brings that setup
// back: it compares the setups (their session JSON), not edit counts. Until the next Start it
// also draws θd of the setup shown, in run time with its approach, on the charts that draw θd
// (also before the first run).
//
// UI thread only.
#pragma once

#include <QObject>

namespace kjosim::ui {

class ChartsPanel;
class MetricsPanel;
class RunController;
class ScenarioModel;
class VerdictBanner;

class PreviousRunMark : public QObject {
  Q_OBJECT

 public:
  PreviousRunMark(ScenarioModel* model, RunController* run, VerdictBanner* banner,
                  ChartsPanel* charts, MetricsPanel* metrics, QObject* parent = nullptr);
  /// The last run (ended) is of another setup than the tabs show.
  bool stale() const { return stale_; }
  /// Looks again (the model or the run changed; a reset).
  void update();

 private:
  ScenarioModel* model_;
  RunController* run_;
  VerdictBanner* banner_;
  ChartsPanel* charts_;
  MetricsPanel* metrics_;
  bool stale_ = false;
};

}  // namespace kjosim::ui
