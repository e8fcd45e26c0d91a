// The page of a background job (the Rehearse tab, the Tune page): one scrolling page that reads
// top to bottom as the title, an intro, the settings, Run and Cancel with the reason Run waits,
// the progress bar and its words, the result in a framed box (a verdict chip, a headline, the
// words), a stale mark and what the result offers. Each add…() puts its part under the previous
// one, so a page is its parts in the order it calls them; the page keeps no job state (the panel
// enables, fills, shows and hides its parts).
//
// Guarantees: nothing is clipped at any width (the page scrolls vertically, never
// horizontally); every part has the same margins, spacing and colours on every page.
//
// UI thread only.
#pragma once

#include <QString>
#include <initializer_list>

class QFormLayout;
class QFrame;
class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QVBoxLayout;
class QWidget;

namespace kjosim::ui {

/// "4.1 s", "12 s", "1 min 5 s": a time left or taken, as a therapist reads it.
QString durationWords(double s);

class JobPage {
 public:
  /// Run (wide) and Cancel, why Run may not start, the progress bar and its words.
  struct RunControls {
    QPushButton* run = nullptr;
    QPushButton* cancel = nullptr;
    QLabel* refusal = nullptr;  // dark orange, bold, plain text; empty while Run may start
    QProgressBar* progress = nullptr;
    QLabel* progress_text = nullptr;
  };
  /// The result: a chip in the verdict colours and a headline on one row, the words under them.
  struct ResultBox {
    QFrame* frame = nullptr;
    QLabel* chip = nullptr;
    QLabel* headline = nullptr;  // bold, wrapped
    QLabel* words = nullptr;     // wrapped, plain text, selectable
    QHBoxLayout* head_row = nullptr;
    QVBoxLayout* layout = nullptr;  // for more lines under the words
  };

  /// Makes the scroll area that fills `panel` (no frame, no horizontal scroll bar) and its page.
  explicit JobPage(QWidget* panel);

  QScrollArea* scroll() const { return scroll_; }
  QWidget* page() const { return page_; }
  QVBoxLayout* layout() const { return layout_; }

  /// The page's title; `lead` (a back button) stands left of it on the title's row.
  QLabel* addTitle(const QString& text, QWidget* lead = nullptr);
  /// Wrapped words in the page's column (an intro, a hint; set later when they depend on the
  /// setup), named `name` when given.
  QLabel* addText(const QString& text = {}, const QString& name = {});
  /// A form of settings whose fields take the width.
  QFormLayout* addForm();
  /// Names: `<name>Cancel`, `<name>Refusal`, `<name>Progress`, `<name>ProgressText`; the run
  /// button is `run_name`. The bar is empty with its text hidden until a job starts ("0 of 1
  /// runs" would mean nothing before the first); `progress_format` is its text then.
  RunControls addRunControls(const QString& name, const QString& run_name, const QString& run_words,
                             const QString& progress_format);
  /// The framed result (`frame_name`; its style sheet is the panel's), the words `words_name`.
  ResultBox addResultBox(const QString& frame_name, const QString& words_name, QLabel* chip);
  /// The stale mark (dark yellow, bold, wrapped), hidden.
  QLabel* addStaleNote(const QString& name);
  /// What the result offers: a button and its note (hint words, wrapped) beside it.
  QLabel* addActionRow(QPushButton* button) { return addActionRow({button}); }
  /// The same with several buttons side by side, in this order, and the note under them.
  QLabel* addActionRow(std::initializer_list<QPushButton*> buttons);

  /// These spin boxes and drop-downs take the wheel only once they have the focus: a wheel
  /// turned to scroll the page over one scrolls the page (it changed a budget on the way).
  void wheelScrollsPage(std::initializer_list<QWidget*> widgets);

 private:
  QScrollArea* scroll_;
  QWidget* page_;
  QVBoxLayout* layout_;
};

}  // namespace kjosim::ui
