#include "ui/window/export_report.h"

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <filesystem>

#include "engine/io/io.h"
#include "engine/io/protocol_io.h"
#include "engine/tune/tune_io.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/report/report_study.h"
#include "ui/report/report_tuning.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/profile_store.h"
#include "ui/tune/tune_panel.h"
#include "ui/window/main_window.h"
#include "ui/window/session_document.h"

namespace kjosim::ui {

namespace {

using State = EngineBridge::State;

/// The tuning report beside the session file shown, when that session still has the tuned
/// controller (an edit of a gain since makes the report's "after" someone else's).
std::optional<ReportTuning> tuningBesideSession(const QString& session_file,
                                                const Scenario& scenario) {
  if (session_file.isEmpty()) return std::nullopt;
  const std::string path = tuneReportPathFor(session_file.toStdString());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  Problems problems;
  auto tuning = loadReportTuning(path, problems);
  if (!tuning) return std::nullopt;
  Scenario tuned = scenario;
  tuned.controller = tuning->report.result.after;
  if (sessionToJson(tuned) != sessionToJson(scenario)) return std::nullopt;
  return tuning;
}

/// The tuning of the Controller tab's tuning panel, when its tuned set is what the Controller tab
/// has now (applied, not edited since): as a report file would hold it (tuneReportJson read
/// back by parseTuneReport, so the GUI and a file give the same section).
std::optional<ReportTuning> appliedTuning(MainWindow& window) {
  auto* panel = window.findChild<TunePanel*>();
  if (!panel || !panel->shown() || !panel->applied()) return std::nullopt;
  const FinishedTuning& t = *panel->shown();
  Problems problems;
  auto report = parseTuneReport(tuneReportJson(t.result, t.base, ""), "", problems);
  if (!report) return std::nullopt;
  ReportTuning out;
  out.report = std::move(*report);
  out.source = QCoreApplication::translate(
      "ExportReport",
      "the tuning applied in this session (Controller tab > Tune for this patient)");
  return out;
}

}  // namespace

QString defaultReportFileName(const Scenario& scenario, const QDate& date) {
  QString id = QString::fromStdString(scenario.profile.patient.id).trimmed();
  for (QChar& c : id) {
    if (!(c.isLetterOrNumber() || c == '-' || c == '_' || c == '.')) c = '-';
  }
  if (id.isEmpty()) id = "patient";
  return id + "-" + date.toString("yyyy-MM-dd") + ".pdf";
}

std::optional<ReportInputs> windowReportInputs(MainWindow& window, QString* error) {
  auto fail = [&](const QString& why) -> std::optional<ReportInputs> {
    if (error) *error = why;
    return std::nullopt;
  };
  RunController& run = *window.runController();
  const EngineBridge& bridge = run.bridge();
  const Scenario shown = window.scenario();
  ReportInputs in;
  const QString file = window.document()->file();
  const bool ended =
      run.hasRun() && (bridge.state() == State::Finished || bridge.state() == State::Stopped ||
                       bridge.state() == State::Faulted);
  if (run.hasRun() && bridge.runActive())
    return fail(QCoreApplication::translate(
        "ExportReport",
        "The run is still going or paused: the report shows a whole run. Let it finish or stop "
        "it (Esc), then export the report."));
  // The window's run, when it is a run of the setup shown (not edited since it started).
  if (ended && sessionToJson(bridge.scenario()) == sessionToJson(shown)) {
    in.scenario = bridge.runAsScenario();
    ReportRun r;
    r.history = std::make_shared<const RunHistory>(run.history());
    r.metrics = judgedMetrics(bridge);
    r.applied_changes = bridge.appliedChanges();
    r.pushes = bridge.pushSpans();
    if (bridge.emergencyStopped()) r.stop_s = bridge.simTime_s();
    r.fault = bridge.fault();
    r.regressor_size = bridge.regressorSize();
    r.protocol_plan = bridge.protocolPlan();
    in.run = std::move(r);
    for (const RunController::Comparison& c : run.comparisons()) {
      ComparisonInput ci;
      ci.label = c.label;
      ci.scenario = in.scenario;  // informative: the run is given
      ReportRun cr;
      cr.history = c.history;
      cr.metrics = c.metrics;
      cr.regressor_size = in.run->regressor_size;
      ci.run = std::move(cr);
      in.comparisons.push_back(std::move(ci));
    }
  } else {
    if (!window.scenarioProblems().isEmpty())
      return fail(QCoreApplication::translate(
                      "ExportReport", "The setup is not valid, so there is no run to report: %1")
                      .arg(window.scenarioProblems().front()));
    in.scenario = shown;
  }
  // The session printed and fingerprinted: the session file's own bytes when they describe the
  // reported run (the fingerprint then matches the file on disk), else the run as a session.
  // A protocol run prints its protocol (a session file would hold one exercise), written out.
  in.session_json = QByteArray::fromStdString(
      in.scenario.protocol ? selfContainedProtocolJson(in.scenario) : sessionToJson(in.scenario));
  QFile f(file);  // not a FIFO or device: open() could wait for ever (engine/io/io.h)
  if (!in.scenario.protocol && !file.isEmpty() && whyNotReadable(file.toStdString()).empty() &&
      f.open(QIODevice::ReadOnly)) {
    const QByteArray bytes = f.readAll();
    Problems problems;
    const auto parsed =
        parseSession(bytes.toStdString(), file.toStdString(), profileDirs(), problems);
    if (parsed && sessionToJson(*parsed) == sessionToJson(in.scenario)) {
      in.session_json = bytes;
      in.session_file_name = QFileInfo(file).fileName();
    }
  }
  if (auto* rehearse = window.findChild<RehearsePanel*>()) {
    const auto study = rehearse->shown();
    if (study && !rehearse->stale() && !study->result.cancelled) {
      in.extra_sections.push_back(
          studyReportSection(std::make_shared<const ReportStudy>(reportStudyOf(*study))));
    }
  }
  if (auto tuning = appliedTuning(window)) {
    in.extra_sections.push_back(
        tuningReportSection(std::make_shared<const ReportTuning>(std::move(*tuning))));
  } else if (auto tuning = tuningBesideSession(file, in.scenario)) {
    in.extra_sections.push_back(
        tuningReportSection(std::make_shared<const ReportTuning>(std::move(*tuning))));
  }
  return in;
}

bool addReportSectionsFromFiles(ReportInputs& in, const QString& study_dir,
                                const QString& tune_report, QString* error) {
  Problems problems;
  std::optional<ReportStudy> study;
  std::optional<ReportTuning> tuning;
  if (!study_dir.isEmpty()) study = loadReportStudy(study_dir.toStdString(), problems);
  if (!tune_report.isEmpty()) tuning = loadReportTuning(tune_report.toStdString(), problems);
  if (!problems.empty()) {
    QStringList lines;
    for (const Problem& p : problems) lines << QString::fromStdString(p.str());
    if (error) *error = lines.join("\n");
    return false;
  }
  if (study)
    in.extra_sections.push_back(
        studyReportSection(std::make_shared<const ReportStudy>(std::move(*study)), in.scenario));
  if (tuning)
    in.extra_sections.push_back(
        tuningReportSection(std::make_shared<const ReportTuning>(std::move(*tuning)), in.scenario));
  return true;
}

bool exportWindowReport(MainWindow& window, const QString& path, QString* error) {
  auto inputs = windowReportInputs(window, error);
  if (!inputs) return false;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool ok = writeReport(*inputs, path, error);
  QApplication::restoreOverrideCursor();
  return ok;
}

QAction* makeExportReportAction(MainWindow* window) {
  auto* action =
      new QAction(QCoreApplication::translate("ExportReport", "Export &report…"), window);
  action->setObjectName("exportReportAction");
  action->setIconText(QCoreApplication::translate("ExportReport", "Report…"));
  action->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  action->setToolTip(QCoreApplication::translate(
      "ExportReport",
      "Export the clinic report (PDF, Ctrl+Shift+E): the verdict, the patient, the exercise, "
      "the controller, the charts and metrics, the comparisons, the rehearsal and the tuning"));
  QObject::connect(action, &QAction::triggered, window, [window] {
    QString error;
    // Refuse before asking for a file name when there is nothing to report.
    if (!windowReportInputs(*window, &error)) {
      QMessageBox::warning(window, QCoreApplication::translate("ExportReport", "Export report"),
                           error);
      return;
    }
    QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (folder.isEmpty() || !QDir(folder).exists()) folder = QDir::homePath();
    const QString name = defaultReportFileName(window->scenario(), QDate::currentDate());
    QString path = QFileDialog::getSaveFileName(
        window, QCoreApplication::translate("ExportReport", "Export report"), folder + "/" + name,
        QCoreApplication::translate("ExportReport", "PDF report (*.pdf)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".pdf";
    if (!exportWindowReport(*window, path, &error)) {
      QMessageBox::warning(
          window, QCoreApplication::translate("ExportReport", "Export report"),
          QCoreApplication::translate("ExportReport", "The report was not written.\n\n%1")
              .arg(error));
      return;
    }
    window->statusBar()->showMessage(
        QCoreApplication::translate("ExportReport", "Report written to %1")
            .arg(QDir::toNativeSeparators(path)),
        10000);
  });
  window->verdictBanner()->setReportAction(action);
  return action;
}

}  // namespace kjosim::ui
