// The clinic report: inputs -> run -> two layout passes onto QPdfWriter -> one atomic write.
// The sections' contents are in report_sections.cpp.
#include "ui/report/report.h"

#include <QBuffer>
#include <QCryptographicHash>
#include <QFileInfo>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QScreen>
#include <stdexcept>

#include "engine/io/io.h"
#include "ui/report/report_sections.h"
#include "ui/run/compare.h"

namespace kjosim::ui {

namespace {

std::function<bool(long long*)>& writeHook() {
  static std::function<bool(long long*)> hook;
  return hook;
}

/// The writer's resolution: the screen's logical dpi, so that a widget rendered at its own
/// pixel size (the charts) keeps the text size it has on screen (report_painter.h).
int reportDpi() {
  const QScreen* screen = QGuiApplication::primaryScreen();
  const int dpi = screen ? static_cast<int>(std::lround(screen->logicalDotsPerInchY())) : 96;
  return dpi > 0 ? dpi : 96;
}

}  // namespace

QString sessionFingerprint(const QByteArray& session_json) {
  return QString::fromLatin1(
      QCryptographicHash::hash(session_json, QCryptographicHash::Sha256).toHex());
}

QString shortFingerprint(const QString& full_hex) {
  if (full_hex.size() <= 16) return full_hex;
  return full_hex.left(8) + QString::fromUtf8("\u2026") + full_hex.right(8);
}

ReportRun rerunForReport(const Scenario& scenario) {
  Scenario sc = scenario;
  sc.run.continuous = false;  // a report shows a finished run: a continuous one to duration_s
  Simulation sim(sc);         // throws std::invalid_argument for an invalid scenario
  auto history = std::make_shared<RunHistory>();
  history->reserve(static_cast<std::size_t>(std::max<long long>(0, sim.plannedSteps())));
  while (sim.advance()) history->append(sim.sample());
  ReportRun run;
  run.history = std::move(history);
  run.metrics = sim.metrics();
  run.metrics.verdict.final = true;
  run.applied_changes = sim.appliedChanges();
  extendPushSpans(run.pushes, sim.appliedExternalTorque(), 0);
  run.fault = sim.fault();
  run.regressor_size = sim.regressorSize();
  run.protocol_plan = sim.protocolPlan();
  return run;
}

QByteArray renderReport(const ReportInputs& inputs_in, QString* error, int* pages) {
  auto fail = [error](const QString& why) {
    if (error) *error = why;
    return QByteArray();
  };
  ReportInputs inputs = inputs_in;
  const FieldProblems problems = checkScenario(inputs.scenario);
  if (!problems.empty()) {
    return fail(QCoreApplication::translate("ReportContent", "invalid scenario: %1")
                    .arg(QString::fromStdString(problems.front().str())));
  }
  try {
    if (!inputs.run) inputs.run = rerunForReport(inputs.scenario);
    for (ComparisonInput& c : inputs.comparisons) {
      if (c.label.isEmpty()) c.label = controllerLabel(c.scenario.controller);
      if (!c.run) c.run = rerunForReport(c.scenario);
    }
  } catch (const std::invalid_argument& e) {
    return fail(QString::fromStdString(e.what()));
  }
  if (!inputs.run->history)
    return fail(QCoreApplication::translate("ReportContent", "the run has no history to chart"));
  for (const ComparisonInput& c : inputs.comparisons) {
    if (!c.run->history)
      return fail(
          QCoreApplication::translate("ReportContent", "the comparison %1 has no history to chart")
              .arg(c.label));
  }

  ReportContent content(inputs);  // the widgets (charts, preview), built once for both passes
  const QString fingerprint = sessionFingerprint(inputs.session_json);
  ReportFooter footer;
  footer.fingerprint =
      QCoreApplication::translate("kjosim::ui::ReportPainter", "Session fingerprint (SHA-256) %1")
          .arg(shortFingerprint(fingerprint));

  // Pass 1 counts the pages, pass 2 draws them with "page n of m"; both on the same kind of
  // writer, so text metrics and page breaks are identical.
  int page_count = 0;
  QByteArray pdf;
  for (int pass = 0; pass < 2; ++pass) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setResolution(reportDpi());
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    writer.setTitle(QCoreApplication::translate("ReportContent", "KJO Sim report: %1")
                        .arg(QString::fromStdString(inputs.scenario.profile.patient.id)));
    writer.setCreator("KJO Sim " + reportVersionText());
    QPainter painter;
    if (!painter.begin(&writer))
      return fail(QCoreApplication::translate("ReportContent", "cannot start the PDF"));
    ReportPainter page(writer, painter, footer, page_count);
    content.draw(page);
    page.finish();
    painter.end();
    page_count = page.pageNumber();
    pdf = bytes;
  }
  if (pages) *pages = page_count;
  return pdf;
}

bool writeReport(const ReportInputs& inputs, const QString& pdf_path, QString* error) {
  QString why;
  const QByteArray pdf = renderReport(inputs, &why);
  if (pdf.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  long long fail_after = -1;
  if (writeHook() && !writeHook()(&fail_after)) {
    // Tests: the atomic writer stops after fail_after bytes, as on a full disk.
    if (fail_after < 0) fail_after = 0;
  } else {
    fail_after = -1;
  }
  std::string err;
  const std::string content(pdf.constData(), static_cast<std::size_t>(pdf.size()));
  if (!writeFileAtomically(QFileInfo(pdf_path).absoluteFilePath().toStdString(), content, &err,
                           fail_after)) {
    if (error) *error = QString::fromStdString(err);
    return false;
  }
  return true;
}

void setReportWriteHookForTests(std::function<bool(long long* fail_after_bytes)> hook) {
  writeHook() = std::move(hook);
}

}  // namespace kjosim::ui
