#include "ui/window/leg_tab.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QTabWidget>
#include <QTimer>

#include "ui/leg/leg_panel.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/run/charts_panel.h"
#include "ui/run/run_controller.h"
#include "ui/setup/scenario_model.h"

namespace kjosim::ui {

namespace {
/// The tabs locked during a run (their panels cannot be edited then).
constexpr int kPatientTab = 0;
constexpr int kExerciseTab = 1;
}  // namespace

LegPanel* addLegTab(QTabWidget* tabs, int index, ScenarioModel* model, RunController* run,
                    ChartsPanel* charts, RehearsePanel* rehearse, QTimer* frame) {
  auto* panel = new LegPanel(tabs);
  tabs->insertTab(index, panel, QCoreApplication::translate("LegTab", "Leg"));
  tabs->setTabToolTip(
      index, QCoreApplication::translate(
                 "LegTab", "The patient's leg in the orthosis: watch it, push it, replay it"));
  panel->showSetup(model->scenario());

  QObject::connect(model, &ScenarioModel::scenarioChanged, panel,
                   [panel, model] { panel->showSetup(model->scenario()); });
  QObject::connect(
      run, &RunController::stateChanged, panel, [panel, run, tabs](EngineBridge::State state) {
        const bool active =
            state == EngineBridge::State::Running || state == EngineBridge::State::Paused;
        if (active && panel->mode() != LegPanel::Mode::Live) {
          panel->startLive(run->bridge().scenario(), &run->history());
          const int shown = tabs->currentIndex();
          if (shown == kPatientTab || shown == kExerciseTab) tabs->setCurrentWidget(panel);
        }
        if (active) return;  // paused or running: touch stays on (a push waits for the step)
        if (state == EngineBridge::State::Idle) {
          panel->forgetRun();
        } else {
          // Queued: after the window's own slot has drained the run's last rows into the
          // history (a run at max speed ends before any frame drained it).
          QMetaObject::invokeMethod(
              panel,
              [panel, run] {
                const EngineBridge& bridge = run->bridge();
                panel->endLive(&run->history(), bridge.emergencyStopped()
                                                    ? std::optional<double>(bridge.simTime_s())
                                                    : std::nullopt);
              },
              Qt::QueuedConnection);
        }
      });
  QObject::connect(run, &RunController::rowsDrained, panel, &LegPanel::showLiveRows);
  QObject::connect(run, &RunController::comparisonsChanged, panel, [panel, run] {
    QList<QPair<QString, std::shared_ptr<const RunHistory>>> runs;
    for (const RunController::Comparison& c : run->comparisons()) runs.append({c.label, c.history});
    panel->setComparisons(runs);
  });

  EngineBridge* bridge = &run->bridge();
  QObject::connect(panel, &LegPanel::dragMoved, bridge,
                   [bridge](SagittalPoint p) { bridge->setDragPointer(p); });
  QObject::connect(panel, &LegPanel::dragReleased, bridge,
                   [bridge] { bridge->setDragPointer(std::nullopt); });
  QObject::connect(panel, &LegPanel::spasmRequested, bridge, &EngineBridge::startSpasm);
  QObject::connect(panel, &LegPanel::effortChanged, bridge, &EngineBridge::setEffort);

  QObject::connect(charts, &ChartsPanel::cursorMoved, panel, &LegPanel::showChartTime);
  QObject::connect(panel, &LegPanel::cursorTimeChanged, charts, &ChartsPanel::setCursorTime);
  QObject::connect(rehearse, &RehearsePanel::replayScenarioRequested, panel,
                   [panel, tabs](const Scenario& sc, const QString& label) {
                     panel->replayScenario(sc, label);
                     tabs->setCurrentWidget(panel);
                   });
  QObject::connect(panel, &LegPanel::openRecordingRequested, panel, [panel, model] {
    const QString path = QFileDialog::getOpenFileName(
        panel, QCoreApplication::translate("LegTab", "Replay a run recording"), QString(),
        QCoreApplication::translate("LegTab", "Run recordings (*.csv);;All files (*)"));
    if (!path.isEmpty()) panel->replayRecording(path, model->scenario());
  });
  QObject::connect(frame, &QTimer::timeout, panel, &LegPanel::frame);
  return panel;
}

}  // namespace kjosim::ui
