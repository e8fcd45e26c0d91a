#include "ui/window/protocol_tab.h"

#include <QAction>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "ui/protocol/protocol_files.h"
#include "ui/protocol/protocol_panel.h"
#include "ui/protocol/protocol_results.h"
#include "ui/protocol/protocol_run_strip.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/protocol/protocol_words.h"
#include "ui/run/charts_panel.h"
#include "ui/run/run_controller.h"
#include "ui/run/suggestion_list.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"

namespace kjosim::ui {

namespace {

/// The strip above the charts (and the tabs): a row of the window's central layout over the
/// splitter, hidden unless a protocol runs, so no other layout changes.
ProtocolRunStrip* addRunStrip(const ProtocolTabParts& p) {
  auto* strip = new ProtocolRunStrip(p.run, p.splitter->parentWidget());
  auto* box = qobject_cast<QVBoxLayout*>(p.splitter->parentWidget()->layout());
  box->insertWidget(box->indexOf(p.splitter), strip);
  for (QAction* a : {strip->skipRestAction(), strip->skipSetAction(), strip->stopSessionAction()})
    p.window->addAction(a);
  return strip;
}

/// The charts zoomed to a block's window (run time), and the block outlined in both timelines.
void showBlockWindow(const ProtocolTabParts& p, ProtocolTab t, int block) {
  const auto plan = p.run->bridge().protocolPlan();
  if (!plan || block < 0 || block >= static_cast<int>(plan->blocks().size())) return;
  const ProtocolBlockPlan& b = plan->blocks()[static_cast<std::size_t>(block)];
  const double start_s = p.run->bridge().protocolStart_s();
  p.charts->setManualRange(start_s + b.t_begin_s, start_s + b.t_end_s);
  t.strip->timeline()->setSelectedBlock(block);
}

}  // namespace

bool openProtocolInto(const ProtocolTabParts& p, ProtocolPanel* panel, const QString& path,
                      const ProfileDirs& dirs, QString* error) {
  QStringList problems;
  const auto sc = openProtocolFile(path, dirs, &problems);
  if (!sc || !sc->protocol) {
    if (error)
      *error = problems.isEmpty()
                   ? QCoreApplication::translate("ProtocolTab", "not a protocol: %1").arg(path)
                   : problems.join("\n");
    return false;
  }
  Scenario setup = *sc;
  setup.protocol.reset();  // the panels' part; the protocol goes to its tab in the same step
  p.views->show(setup, QCoreApplication::translate("ProtocolTab", "From protocol %1").arg(path),
                QCoreApplication::translate("ProtocolTab", "Open protocol %1")
                    .arg(QString::fromStdString(sc->protocol->name)));
  panel->setProtocol(sc->protocol);
  p.history->protocolEdited({});
  return true;
}

ProtocolTab addProtocolTab(const ProtocolTabParts& p, const ProfileDirs& dirs) {
  ProtocolTab t;
  t.panel = new ProtocolPanel(p.model, dirs, p.tabs);
  const int index = p.tabs->addTab(t.panel, QCoreApplication::translate("ProtocolTab", "Protocol"));
  p.tabs->setTabToolTip(
      index, QCoreApplication::translate(
                 "ProtocolTab", "A therapy session: blocks of exercises in sets, reps and rests"));
  t.strip = addRunStrip(p);
  ProtocolPanel* panel = t.panel;

  p.history->setProtocolPart(
      {[panel] { return panel->protocol(); },
       [panel](const std::optional<ProtocolSpec>& s) { panel->setProtocol(s); },
       &protocolEditWords});
  QObject::connect(panel, &ProtocolPanel::edited, p.history, &EditHistory::protocolEdited);
  QObject::connect(panel, &ProtocolPanel::fieldFinished, p.history, &EditHistory::seal);
  // Ctrl+Z in a field of the tab undoes the setup, as in the other tabs' forms.
  for (QLineEdit* e : panel->findChildren<QLineEdit*>()) e->installEventFilter(p.history);
  QObject::connect(
      panel, &ProtocolPanel::bundledRequested, panel, [p, panel, dirs](const QString& path) {
        QString error;
        if (!openProtocolInto(p, panel, path, dirs, &error))
          QMessageBox::warning(p.window, QCoreApplication::translate("ProtocolTab", "Not opened"),
                               error);
      });

  t.open = new QAction(QCoreApplication::translate("ProtocolTab", "Open &protocol…"), p.window);
  QObject::connect(t.open, &QAction::triggered, panel, [p, panel, dirs] {
    if (p.run->active()) return;
    const QString path = QFileDialog::getOpenFileName(
        p.window, QCoreApplication::translate("ProtocolTab", "Open protocol"), QString(),
        QCoreApplication::translate("ProtocolTab", "Protocol (*.json);;All files (*)"));
    QString error;
    if (!path.isEmpty() && !openProtocolInto(p, panel, path, dirs, &error))
      QMessageBox::warning(p.window, QCoreApplication::translate("ProtocolTab", "Not opened"),
                           error);
  });
  t.save = new QAction(QCoreApplication::translate("ProtocolTab", "Save pro&tocol as…"), p.window);
  QObject::connect(t.save, &QAction::triggered, panel, [p, panel] {
    if (!p.model->scenario().protocol) {
      QMessageBox::information(
          p.window, QCoreApplication::translate("ProtocolTab", "No protocol"),
          QCoreApplication::translate("ProtocolTab",
                                      "Tick \"Run this protocol\" in the Protocol tab first."));
      return;
    }
    const QString path = QFileDialog::getSaveFileName(
        p.window, QCoreApplication::translate("ProtocolTab", "Save protocol"),
        QString::fromStdString(panel->spec().name) + ".json",
        QCoreApplication::translate("ProtocolTab", "Protocol (*.json)"));
    QString error;
    if (!path.isEmpty() && !saveProtocolFile(path, p.model->scenario(), &error))
      QMessageBox::warning(p.window, QCoreApplication::translate("ProtocolTab", "Not saved"),
                           error);
  });

  // The run: the tab locked while it goes, the strip and the results live.
  ProtocolRunStrip* strip = t.strip;
  auto results = [p, panel] {
    if (!p.run->hasRun() || !p.run->bridge().protocolPlan()) {
      panel->results()->clearResults(QCoreApplication::translate(
          "ProtocolTab", "Run the protocol to see the results per block."));
      return;
    }
    panel->results()->showResults(judgedMetrics(p.run->bridge()).blocks);
  };
  QObject::connect(p.run, &RunController::stateChanged, panel,
                   [p, panel, strip, results](EngineBridge::State state) {
                     const bool active = state == EngineBridge::State::Running ||
                                         state == EngineBridge::State::Paused;
                     panel->setEditable(!active);
                     strip->refresh();
                     results();
                     if (active && p.run->bridge().protocolPlan())
                       panel->lowerTabs()->setCurrentWidget(panel->resultsPage());
                   });
  // 5 times a second while running: the strip and the table (a frame redraws the charts).
  auto* tick = new QTimer(panel);
  tick->setInterval(200);
  QObject::connect(tick, &QTimer::timeout, panel, [p, strip, results] {
    if (!p.run->active()) return;
    strip->refresh();
    results();
  });
  tick->start();
  QObject::connect(&p.run->bridge(), &EngineBridge::protocolSkipped, panel, results);
  // The grey θd of the setup drawn ahead of the run is the plan before the skip: no longer what
  // the run follows.
  QObject::connect(&p.run->bridge(), &EngineBridge::protocolSkipped, panel,
                   [p] { p.charts->setNextReference({}); });
  // A block selected: the charts zoomed to it and what to do next about its reasons. Its
  // suggestions act as the verdict banner's do (Apply, Try it with before → after, Tune).
  auto suggest = [p, panel](int block) {
    panel->showBlockSuggestions(block, panel->results()->blocks(), p.model->edited());
  };
  QObject::connect(panel->results(), &ProtocolResults::blockSelected, panel,
                   [p, t, suggest](int block) {
                     showBlockWindow(p, t, block);
                     suggest(block);
                   });
  // The run over (or a new one started): the suggestions of the row still selected, anew.
  QObject::connect(p.run, &RunController::stateChanged, panel,
                   [panel, suggest] { suggest(panel->results()->currentRow()); });
  if (p.banner) {
    SuggestionList* list = panel->blockSuggestions();
    QObject::connect(list, &SuggestionList::applyRequested, p.banner,
                     &VerdictBanner::applyRequested);
    QObject::connect(list, &SuggestionList::tryRequested, p.banner, &VerdictBanner::tryRequested);
    QObject::connect(list, &SuggestionList::tuneRequested, p.banner, &VerdictBanner::tuneRequested);
  }
  QObject::connect(strip, &ProtocolRunStrip::blockClicked, panel, [p, t](int block) {
    t.panel->results()->selectRow(block);
    showBlockWindow(p, t, block);
  });
  return t;
}

}  // namespace kjosim::ui
