// The run's verdict (engine verdict.h) where a therapist looks first: above the charts, live
// while the run goes ("so far") and final after it, in colour AND words (a symbol and "OK" /
// "CAUTION" / "NOT OK"), with the reasons and their times.
//
// Its height is fixed (a headline and two lines of reasons; all of them on hover), so a verdict
// that appears, changes or grows never moves the charts under the pointer.
//
// Also here: the verdict of the bridge's run including an emergency stop (judgedMetrics), its
// plain-text form, and the charts image with the verdict written above them (for PNG export).
//
// UI thread only.
#pragma once

#include <QColor>
#include <QFrame>
#include <QImage>
#include <QString>
#include <functional>
#include <optional>

#include "engine/run/metrics.h"
#include "engine/run/suggestions.h"

class QAction;
class QHBoxLayout;
class QFontMetrics;
class QLabel;
class QPixmap;
class QToolButton;

namespace kjosim::ui {

class EngineBridge;
class SuggestionList;

/// The bridge's latest metrics, with an emergency stop of its run added to the verdict.
RunMetrics judgedMetrics(const EngineBridge& bridge);

/// "Verdict: Not OK" and one line per reason (with "so far" while the run goes on).
QString verdictHeadline(const Verdict& verdict);
QString verdictPlainText(const Verdict& verdict);

/// The banner's look for a level, as a style sheet for the QFrame named `frame` and its
/// QLabel#verdictChip (the Rehearse tab's study verdict uses it too), and the chip's symbol and
/// word ("\u2714 OK").
QString verdictStyleSheet(VerdictLevel level, const QString& frame);
QString verdictChipText(VerdictLevel level);
/// The widest chip text of the three levels in `fm`: a chip as wide never shifts its neighbours.
int widestVerdictChip_px(const QFontMetrics& fm);
/// The chip's background and text colours and the band's background for a level (the PDF
/// report draws the same look, report.h).
struct VerdictColours {
  QColor chip_bg, chip_fg, band_bg;
};
VerdictColours verdictColours(VerdictLevel level);
/// The verdict chip ("OK", "CAUTION", "NOT OK"): bold, a fixed width that fits the longest
/// word, so the text beside it never shifts. The run banner and the rehearsal verdict use it.
QLabel* makeVerdictChip(QWidget* parent);

/// `charts` with the verdict (headline, reasons, summary) drawn in a band above them.
QImage withVerdictHeader(const QPixmap& charts, const Verdict& verdict, const QString& context);
/// Saves `charts` as PNG, with the verdict of `bridge`'s run above them (none: no run yet).
bool saveWithVerdict(const QPixmap& charts, const EngineBridge* bridge, const QString& context,
                     const QString& path);

class VerdictBanner : public QFrame {
  Q_OBJECT

 public:
  explicit VerdictBanner(QWidget* parent = nullptr);
  /// Shows a verdict; context names the run (e.g. "FFOASMC, pseudo-sign · t = 4.2 s").
  void showVerdict(const Verdict& verdict, const QString& context);
  /// No verdict: a neutral banner saying that a run just started, or that none has yet.
  void clear(bool run_started);
  /// The verdict shown is of another setup than the one in the tabs: grey, and the headline
  /// says so first (staleWords()); false when the setup is the run's again.
  void setStale(bool stale);
  bool isStale() const { return stale_; }
  /// The stale headline's first words, in the language installed.
  static QString staleWords();
  /// Puts a button for `action` (File > Export report…) at the banner's right end, beside the
  /// verdict it reports; the button follows the action (text, tooltip, enabled).
  void setReportAction(QAction* action);
  QToolButton* reportButton() const { return report_button_; }
  /// "Details": every reason in full, wrapped, in a popup under the banner (the two lines
  /// elide them at a narrow width); enabled while a verdict is shown.
  QToolButton* detailsButton() const { return details_button_; }
  /// The popup of detailsButton(), or nullptr before the first click (tests).
  QFrame* detailsPopup() const { return details_popup_; }
  void showDetails();

  /// "What to do next…" (Alt+N): the reasons' suggestions (suggestion_list.h) in a popup under
  /// the banner, computed when it opens from the setup `source` gives (the setup now); enabled
  /// while a verdict with reasons is shown. Its buttons' clicks come out as the signals below.
  void setScenarioSource(std::function<Scenario()> source) { scenario_source_ = std::move(source); }
  QToolButton* suggestionsButton() const { return next_button_; }
  void showSuggestions();
  /// The list in the popup, or nullptr before the first showSuggestions() (tests).
  SuggestionList* suggestionList() const { return list_; }
  /// A suggestion named `words` is being tried: the verdict shown now is "before", and the next
  /// final verdict is shown beside it (comparison()) until a run that is not a try starts.
  void beginTry(const QString& words);
  /// "Tried “…”: Not OK (1 reason) → Caution (1 reason)", or "" (the tooltip and the list
  /// show it; the headline says "Not OK → Caution · tried “…”").
  QString comparison() const { return comparison_; }

  bool hasVerdict() const { return has_verdict_; }
  VerdictLevel level() const { return verdict_.level; }
  /// What is on screen: the chip's word, the headline, the reason lines (tests, screenshots).
  QString chipText() const;
  QString headlineText() const;
  QString detailText() const;

 signals:
  void applyRequested(const kjosim::Suggestion& suggestion);
  void tryRequested(const kjosim::Suggestion& suggestion);
  void tuneRequested();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void layoutDetails();  // fits the reasons into the two fixed lines at the current width
  QLabel* chip_ = nullptr;
  QLabel* headline_ = nullptr;
  QLabel* details_ = nullptr;
  QHBoxLayout* row_ = nullptr;
  QToolButton* report_button_ = nullptr;
  QToolButton* details_button_ = nullptr;
  QFrame* details_popup_ = nullptr;
  QLabel* details_full_ = nullptr;
  QToolButton* next_button_ = nullptr;
  QFrame* suggestions_popup_ = nullptr;
  SuggestionList* list_ = nullptr;
  std::function<Scenario()> scenario_source_;
  std::optional<Verdict> try_before_;  // the verdict before the suggestion being tried
  QString try_words_, compared_words_;
  Verdict compared_before_;
  QString comparison_;
  Verdict verdict_;
  QString context_;
  bool has_verdict_ = false;
  bool stale_ = false;
};

}  // namespace kjosim::ui
