#include "report_command.h"

#include <QFile>
#include <QFileInfo>
#include <iostream>
#include <string_view>

#include "cli_common.h"
#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "ui/report/report.h"
#include "ui/run/compare.h"
#include "ui/setup/profile_store.h"
#include "ui/window/export_report.h"

namespace kjosim::app {

namespace {

using cli::kExitInvalid;
using cli::kExitNotWritten;
using cli::kExitOk;

int fail(int code, const QString& message) {
  // Messages quote the session's text (and paths): nothing raw reaches the terminal.
  std::cerr << "kjosim: " << printableText(message.toStdString()) << "\n";
  return code;
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

}  // namespace

bool wantsReport(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    if (a == "--") return false;
    if (a == "--report" || a == "-report" || startsWith(a, "--report=")) return true;
  }
  return false;
}

bool choosesPlatform(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    if (a == "--") return false;
    if (a == "-platform" || a == "--platform" || startsWith(a, "-platform=") ||
        startsWith(a, "--platform="))
      return true;
  }
  return false;
}

int runReportCommand(const ReportCommand& c) {
  using namespace kjosim::ui;
  if (c.session_file.isEmpty()) return fail(kExitInvalid, "--report needs --session FILE.json");
  if (c.output_pdf.isEmpty()) return fail(kExitInvalid, "--report needs an OUT.pdf");
  // Checked before opening: a FIFO with no writer would make open() wait for ever.
  // (A missing file is left to QFile's own "cannot read" message.)
  if (const std::string why = whyNotReadable(c.session_file.toStdString());
      !why.empty() && QFileInfo::exists(c.session_file))
    return fail(kExitInvalid, c.session_file + ": " + QString::fromStdString(why));
  QFile file(c.session_file);
  if (!file.open(QIODevice::ReadOnly)) {
    return fail(kExitInvalid, c.session_file + ": cannot read: " + file.errorString());
  }
  ReportInputs in;
  in.session_json = file.readAll();
  in.session_file_name = QFileInfo(c.session_file).fileName();
  Problems problems;
  // The bytes parsed are the bytes fingerprinted: the report describes exactly this file.
  const std::optional<Scenario> sc = parseSession(
      in.session_json.toStdString(), c.session_file.toStdString(), profileDirs(), problems);
  if (!sc) {
    return fail(kExitInvalid,
                QString::fromStdString(problems.empty() ? std::string("invalid session")
                                                        : problems.front().str()));
  }
  const FieldProblems invalid = checkScenario(*sc);
  if (!invalid.empty()) {
    return fail(kExitInvalid,
                c.session_file + ": cannot run: " + QString::fromStdString(invalid.front().str()));
  }
  in.scenario = *sc;
  for (const QString& item : c.compare.split(',', Qt::SkipEmptyParts)) {
    const QStringList parts = item.split(':');
    const ControlLawInfo* law = findControlLaw(parts.value(0).toStdString());
    int sw = 0;
    if (parts.size() > 1) {
      sw = -1;
      for (std::size_t i = 0; i < kSwitchingNames.size(); ++i) {
        if (parts.value(1).toStdString() == kSwitchingNames[i]) sw = static_cast<int>(i);
      }
    }
    if (!law || sw < 0 || parts.size() > 2) {
      return fail(kExitInvalid,
                  QString::fromStdString("--compare must be a list of " + controlLawTokens("|") +
                                         "[:pseudo|sign|sat|tanh]"));
    }
    ComparisonInput cmp;
    cmp.scenario = *sc;  // as the window's Compare: the same run, another controller
    cmp.scenario.controller.type = law->type;
    cmp.scenario.controller.switching = static_cast<SwitchingFunction>(sw);
    cmp.label = controllerLabel(cmp.scenario.controller);
    const FieldProblems cmp_invalid = checkScenario(cmp.scenario);
    if (!cmp_invalid.empty()) {
      return fail(kExitInvalid, "--compare " + item + ": cannot run: " +
                                    QString::fromStdString(cmp_invalid.front().str()));
    }
    in.comparisons.push_back(std::move(cmp));
  }
  QString error;
  if (!addReportSectionsFromFiles(in, c.study_dir, c.tune_report, &error))
    return fail(kExitInvalid, error);  // --study / --tune-report refused: nothing written
  if (!writeReport(in, c.output_pdf, &error)) {
    return fail(kExitNotWritten, c.output_pdf + ": report not written: " + error);
  }
  return kExitOk;  // the PDF written
}

}  // namespace kjosim::app
