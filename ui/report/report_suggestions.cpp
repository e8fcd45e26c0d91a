// The clinic report's "What to do next" under the verdict: each reason's suggestions
// (engine/run/suggestions.h) for the setup of the run reported, in the words the GUI shows, with
// what each changes.
#include <QCoreApplication>
#include <QStringList>

#include "engine/run/suggestions.h"
#include "ui/report/report_painter.h"
#include "ui/report/report_sections.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

namespace {
QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

/// "controller.chi_min = 0.01"; a table by its name only (its rows are in the CLI's JSON).
QString editWords(const ScenarioEdit& e) {
  if (!e.value.empty() && e.value.front() == '[')
    return QCoreApplication::translate("ReportSuggestions", "%1 (a new table)").arg(qs(e.path));
  return qs(e.path) + " = " + qs(e.value);
}
}  // namespace

void ReportContent::suggestions(ReportPainter& page) {
  const Verdict& v = in_.run->metrics.verdict;
  if (v.reasons.empty()) return;
  page.subheading(QCoreApplication::translate("ReportSuggestions", "What to do next"), 20.0);
  for (const VerdictReason& r : v.reasons) {
    const std::vector<Suggestion> list = suggestionsFor(r, in_.scenario);
    page.paragraph(localVerdictWords(r.level) + ": " + localText(r.phrase, r.text), 8.0, true);
    if (list.empty())
      page.paragraph(QCoreApplication::translate("ReportSuggestions",
                                                 "No suggestion for this reason with this setup."),
                     8.0);
    for (const Suggestion& s : list) {
      QStringList what;
      for (const ScenarioEdit& e : s.edits) what << editWords(e);
      if (s.action == kTuneAction)
        what << QCoreApplication::translate("ReportSuggestions",
                                            "Controller tab > Tune for this patient");
      page.paragraph(QString::fromUtf8("\u2022 ") + localText(s.words_phrase, s.words) +
                         QString::fromUtf8(" \u2014 ") + localText(s.why_phrase, s.why) + " (" +
                         what.join("; ") + ")",
                     8.0);
    }
  }
}

}  // namespace kjosim::ui
