// The clinic report (ui/report/report.h) read back as a reader of the PDF would: pdftotext for
// the words, pdfinfo for the pages, pdfimages for "no screenshots". The numbers and the verdict
// must be the window's own, word for word: the test runs the real window on the same session
// (the Start button, max speed) and compares what its metrics panel and verdict banner show.
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <catch2/catch.hpp>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "report_test_support.h"
#include "ui/report/report.h"
#include "ui/run/chart_table.h"
#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/verdict_banner.h"
#include "ui/widgets/labels.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

int pdfPages(const QString& pdf) {
  for (const QString& line : poppler("pdfinfo", {pdf}).split('\n')) {
    if (line.startsWith("Pages:")) return line.mid(6).trimmed().toInt();
  }
  return -1;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The default scenario as a session file's bytes, and the inputs of its report.
ReportInputs defaultInputs() {
  return inputsFor(defaultScenario(), "default.json");
}

}  // namespace

TEST_CASE("the report says what the window says: patient id, verdict, every metric", "[report]") {
  ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  const QString session = shown.dir.path() + "/default.json";
  const ReportInputs base = defaultInputs();
  {
    QFile f(session);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write(base.session_json);
  }
  QString error;
  REQUIRE(w.loadSessionFile(session, &error));
  w.setSpeedFactor(0.0);
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QWidget* start = bar->widgetForAction(w.startAction());
  REQUIRE(start);
  QTest::mouseClick(start, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  spin(100);
  REQUIRE(w.bridge().state() == EngineBridge::State::Finished);

  ReportInputs in = base;
  in.scenario = w.scenario();
  const QString pdf = shown.dir.path() + "/report.pdf";
  REQUIRE(writeReport(in, pdf, &error));
  const QString words = pdfWords(pdf);

  CHECK(words.contains("Patient id (pseudonymous) " +
                       QString::fromStdString(in.scenario.profile.patient.id)));
  CHECK(words.contains("Session file default.json"));
  // The verdict: the banner's chip word and every line of its plain text (its tooltip).
  VerdictBanner* banner = w.verdictBanner();
  REQUIRE(banner->hasVerdict());
  CHECK(words.contains(banner->chipText()));
  for (const QString& line : banner->toolTip().split('\n')) {
    INFO(line.toStdString());
    CHECK(words.contains(line.simplified()));
  }
  // Every metric exactly as the metrics panel prints it, in the metrics table's row.
  MetricsPanel* panel = w.metricsPanel();
  const QString rms = panel->value("rms_error");
  REQUIRE_FALSE(rms.isEmpty());
  CHECK(words.contains("RMS error " + rms + " Root mean square"));
  for (const MetricRow& row : metricRows(judgedMetrics(w.bridge()))) {
    INFO(row.key.toStdString());
    CHECK(panel->value(row.key) == row.value);
    CHECK(words.contains(row.label + " " + row.value));
  }
  CHECK(words.contains("Simulated time " + panel->timeText()));
  // The fingerprint: the SHA-256 of the session file's bytes, whole in the header and in the
  // appendix, abbreviated in every footer.
  const QString sha = QString::fromLatin1(
      QCryptographicHash::hash(readAll(session), QCryptographicHash::Sha256).toHex());
  CHECK(words.count(sha) >= 2);
  const int pages = pdfPages(pdf);
  REQUIRE(pages >= 5);
  for (int p = 1; p <= pages; ++p) {
    INFO("page " << p);
    const QString page = pdfWords(pdf, p);
    CHECK(page.contains(QString("page %1 of %2").arg(p).arg(pages)));
    CHECK(page.contains("Simulation \u2014 not a clinical guarantee"));
    CHECK(page.contains(sha.left(8) + QString::fromUtf8("\u2026") + sha.right(8)));
    // No empty page: more on it than the footer (note, fingerprint, page number), the last one
    // too (it held only the tail of the appendix's session file once the STA gains were added).
    CHECK(page.size() > 150 + 100);
  }
}

TEST_CASE("the report's sections come in the issue's order, charts as vectors", "[report]") {
  ReportInputs in = defaultInputs();
  ComparisonInput cmp;
  cmp.scenario = in.scenario;
  cmp.scenario.controller.type = ControllerType::Itsmc;
  in.comparisons.push_back(cmp);
  int calls = 0;
  in.extra_sections.push_back({"Rehearsal (test section)", [&calls](ReportPainter& page) {
                                 ++calls;
                                 page.paragraph("Drawn by the section itself.");
                               }});
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/cmp.pdf";
  QString error;
  int pages = 0;
  const QByteArray bytes = renderReport(in, &error, &pages);
  REQUIRE_FALSE(bytes.isEmpty());
  CHECK(calls == 2);  // the counting pass and the real one
  REQUIRE(writeReport(in, pdf, &error));
  CHECK(calls == 4);
  CHECK(pdfPages(pdf) == pages);
  const QString words = pdfWords(pdf);
  QStringList order{"Verdict",
                    "Patient and orthosis",
                    "Derived plant",
                    "Exercise",
                    "Controller",
                    "Gains",
                    "Charts over the whole run",
                    "Poses at the moments that matter",
                    "Metrics",
                    "Comparisons",
                    "Rehearsal (test section)",
                    "Drawn by the section itself.",
                    "Appendix: the session file"};
  int at = 0;
  for (const QString& heading : order) {
    INFO(heading.toStdString());
    const int next = words.indexOf(heading, at);
    CHECK(next >= at);
    if (next >= 0) at = next;
  }
  // Every chart of the window's table, with its title and axis title (units), as text.
  for (const ChartSpec& spec : defaultCharts()) {
    INFO(spec.y.title.toStdString());
    CHECK(words.contains(spec.title.simplified()));
    CHECK(words.contains(spec.y.title.simplified()));
  }
  // Every gain of the law with its GUI label.
  for (std::string_view gain : controlLaw(in.scenario.controller.type).gains) {
    CHECK(words.contains(
        fieldLabel(QString::fromUtf8(gain.data(), int(gain.size())), "controller.").simplified()));
  }
  // The comparison's column: its label and its metrics as metricRows() prints them.
  const QString label = controllerLabel(cmp.scenario.controller);
  CHECK(words.contains("Comparison 1 " + label));
  const ReportRun cmp_run = rerunForReport(cmp.scenario);
  const ReportRun main_run = rerunForReport(in.scenario);
  CHECK(words.contains("RMS error " + metricRows(main_run.metrics)[0].value + " " +
                       metricRows(cmp_run.metrics)[0].value));
  // No picture anywhere: the charts and the preview are lines and text, not screenshots.
  const QStringList images = poppler("pdfimages", {"-list", pdf}).trimmed().split('\n');
  CHECK(images.size() == 2);  // the two header lines of the list, no image row
}

TEST_CASE("the report is written whole or not at all", "[report]") {
  QTemporaryDir dir;
  const QString pdf = dir.path() + "/report.pdf";
  const QByteArray old_report = "%PDF-1.4 an earlier report, kept intact\n";
  {
    QFile f(pdf);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write(old_report);
  }
  QString error;
  SECTION("a write that fails half way (disk full) leaves the old report and no temporary file") {
    long long total = 0;
    setReportWriteHookForTests([&total](long long* fail_after) {
      *fail_after = 20000;  // bytes: within the PDF, which is larger
      total = *fail_after;
      return false;
    });
    CHECK_FALSE(writeReport(defaultInputs(), pdf, &error));
    setReportWriteHookForTests({});
    CHECK(total == 20000);
    CHECK_FALSE(error.isEmpty());
    CHECK(readAll(pdf) == old_report);
    CHECK(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden) == QStringList{"report.pdf"});
    // Without the failure the same call replaces it with a whole PDF.
    REQUIRE(writeReport(defaultInputs(), pdf, &error));
    const QByteArray fresh = readAll(pdf);
    CHECK(fresh.startsWith("%PDF-"));
    CHECK(fresh.trimmed().endsWith("%%EOF"));
    CHECK(fresh.size() > 20000);
  }
  SECTION("a folder that does not exist: refused, nothing made") {
    CHECK_FALSE(writeReport(defaultInputs(), dir.path() + "/missing/report.pdf", &error));
    CHECK(error.contains("missing"));
    CHECK_FALSE(QFileInfo::exists(dir.path() + "/missing"));
  }
  SECTION("an invalid scenario: refused with the reason, nothing written") {
    ReportInputs in = defaultInputs();
    in.scenario.run.duration_s = -1.0;
    CHECK_FALSE(writeReport(in, pdf, &error));
    CHECK(error.contains("run.duration_s"));
    CHECK(readAll(pdf) == old_report);
    CHECK(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden) == QStringList{"report.pdf"});
  }
}

TEST_CASE("the report's fingerprint is the SHA-256 of the session bytes", "[report]") {
  // Known vector: SHA-256("abc").
  CHECK(sessionFingerprint("abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(shortFingerprint(sessionFingerprint("abc")) == QString::fromUtf8("ba7816bf\u2026f20015ad"));
  CHECK(reportVersionText().startsWith("0."));
  CHECK(reportVersionText().contains("(git "));
}
