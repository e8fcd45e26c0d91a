#include "ui/run/previous_run_mark.h"

#include <algorithm>

#include "engine/io/io.h"
#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/run_controller.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/run_reference.h"
#include "ui/setup/scenario_model.h"

namespace kjosim::ui {

namespace {
constexpr double kContinuousPreview_s = 20.0;  // a run until stopped: its first 20 s
}

PreviousRunMark::PreviousRunMark(ScenarioModel* model, RunController* run, VerdictBanner* banner,
                                 ChartsPanel* charts, MetricsPanel* metrics, QObject* parent)
    : QObject(parent),
      model_(model),
      run_(run),
      banner_(banner),
      charts_(charts),
      metrics_(metrics) {
  connect(model_, &ScenarioModel::scenarioChanged, this, &PreviousRunMark::update);
  connect(run_, &RunController::stateChanged, this, &PreviousRunMark::update);
  update();
}

void PreviousRunMark::update() {
  const Scenario& shown = model_->scenario();
  const bool ended = run_->hasRun() && !run_->active();
  // The bridge's scenario has the gains in force at the end: live changes are the run's own.
  stale_ = ended && sessionToJson(run_->bridge().scenario()) != sessionToJson(shown);
  banner_->setStale(stale_);
  const QString note = stale_ ? tr("previous setup — press Start") : QString();
  charts_->setStaleNote(note);
  metrics_->setStaleNote(note);
  if ((!run_->hasRun() || stale_) && model_->valid()) {
    const double end_s = shown.run.continuous
                             ? std::max(kContinuousPreview_s, 2.0 * shown.run.approach_s)
                             : shown.run.duration_s;
    charts_->setNextReference(runReferencePoints(shown, end_s));
  } else {
    charts_->setNextReference({});
  }
  charts_->redraw(false);
}

}  // namespace kjosim::ui
