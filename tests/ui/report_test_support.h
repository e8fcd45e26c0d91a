// Helpers shared by the report tests (report_test, report_words_test, report_sections_test): the
// PDF read back with poppler's tools as a reader would, and the inputs of the report of one
// scenario. Catch2 REQUIREs inside, so call from a test case.
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <catch2/catch.hpp>

#include "engine/io/io.h"
#include "ui/report/report.h"

namespace kjosim::ui::test {

/// Output of a poppler tool (pdftotext, pdfinfo, pdfimages); it must run and succeed.
inline QString poppler(const QString& tool, const QStringList& args) {
  QProcess p;
  p.start(tool, args);
  REQUIRE(p.waitForFinished(30000));
  REQUIRE(p.exitCode() == 0);
  return QString::fromUtf8(p.readAllStandardOutput());
}

/// The text of the PDF (of one page when page > 0) with every run of white space made one space
/// (a wrapped line and an unwrapped one read the same).
inline QString pdfWords(const QString& pdf, int page = 0) {
  QStringList args;
  if (page > 0) args << "-f" << QString::number(page) << "-l" << QString::number(page);
  args << pdf << "-";
  return poppler("pdftotext", args).simplified();
}

/// The inputs of the report of `scenario`, as if it were the session file `file_name`.
inline ReportInputs inputsFor(const Scenario& scenario, const QString& file_name) {
  ReportInputs in;
  in.scenario = scenario;
  in.session_json = QByteArray::fromStdString(sessionToJson(scenario));
  in.session_file_name = file_name;
  return in;
}

}  // namespace kjosim::ui::test
