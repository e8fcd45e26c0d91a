#include "ui/run/suggestion_list.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

namespace {
QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

/// "Not OK (2 reasons)": the level in words and how many reasons it has.
QString levelWithCount(const Verdict& v) {
  const int n = static_cast<int>(v.reasons.size());
  return SuggestionList::tr("%1 (%n reason(s))", "verdict level and how many reasons", n)
      .arg(localVerdictWords(v.level));
}

QString reasonLines(const Verdict& v) {
  QStringList lines;
  for (const VerdictReason& r : v.reasons) {
    lines << QString::fromUtf8("\u2022 ") + localVerdictWords(r.level) + ": " +
                 localText(r.phrase, r.text);
  }
  if (lines.isEmpty()) lines << localText(v.summary_phrase, v.summary);
  return lines.join("\n");
}

QLabel* wrapped(const QString& text, QWidget* parent) {
  auto* l = new QLabel(text, parent);
  l->setTextFormat(Qt::PlainText);
  l->setWordWrap(true);
  return l;
}
}  // namespace

QString comparisonText(const Verdict& before, const Verdict& after, const QString& words) {
  return SuggestionList::tr("Tried \u201C%1\u201D: %2 \u2192 %3")
      .arg(words, levelWithCount(before), levelWithCount(after));
}

SuggestionList::SuggestionList(QWidget* parent) : QFrame(parent) {
  setObjectName("suggestionList");
  setAccessibleName(tr("What to do next"));
  auto* box = new QVBoxLayout(this);
  box->setContentsMargins(10, 8, 10, 8);
  box->setSpacing(6);
  comparison_ = wrapped({}, this);
  comparison_->setObjectName("suggestionComparison");
  comparison_->hide();
  box->addWidget(comparison_);
  rows_ = new QVBoxLayout();
  rows_->setSpacing(4);
  box->addLayout(rows_);
}

void SuggestionList::setVerdict(const Verdict& verdict, const Scenario& scenario) {
  for (QWidget* w : row_widgets_) {
    w->hide();
    w->setParent(nullptr);  // out of findChild() at once; deleted once its click has returned
    w->deleteLater();
  }
  row_widgets_.clear();
  suggestions_.clear();
  if (verdict.reasons.empty()) {
    QLabel* none = wrapped(tr("The verdict is OK: nothing to do."), this);
    rows_->addWidget(none);
    row_widgets_.push_back(none);
  }
  for (const VerdictReason& r : verdict.reasons) {
    QLabel* head = wrapped(localVerdictWords(r.level) + ": " + localText(r.phrase, r.text), this);
    QFont bold = head->font();
    bold.setBold(true);
    head->setFont(bold);
    rows_->addWidget(head);
    row_widgets_.push_back(head);
    const std::vector<Suggestion> list = suggestionsFor(r, scenario);
    if (list.empty()) {
      QLabel* none = wrapped(tr("No suggestion for this reason with this setup."), this);
      rows_->addWidget(none);
      row_widgets_.push_back(none);
    }
    for (const Suggestion& s : list) addSuggestionRow(s);
  }
}

void SuggestionList::addSuggestionRow(const Suggestion& s) {
  suggestions_.push_back(s);
  auto* row = new QWidget(this);
  row->setObjectName(qs("suggestion_" + s.id));
  auto* line = new QHBoxLayout(row);
  line->setContentsMargins(12, 0, 0, 0);
  auto* text = new QVBoxLayout();
  text->setSpacing(0);
  const QString words_text = localText(s.words_phrase, s.words);
  const QString why_text = localText(s.why_phrase, s.why);
  QLabel* words = wrapped(words_text, row);
  QLabel* why = wrapped(why_text, row);
  QFont small = why->font();
  small.setPointSizeF(small.pointSizeF() * 0.9);
  why->setFont(small);
  QStringList edits;
  for (const ScenarioEdit& e : s.edits) edits << qs(e.str());
  const QString tip = why_text + (edits.isEmpty() ? QString() : "\n" + edits.join("\n"));
  words->setToolTip(tip);
  why->setToolTip(tip);
  text->addWidget(words);
  text->addWidget(why);
  line->addLayout(text, 1);
  auto button = [&](const QString& label, const QString& kind, const QString& accessible) {
    auto* b = new QPushButton(label, row);
    b->setObjectName(qs(s.id) + "_" + kind);
    b->setAccessibleName(accessible);
    b->setAccessibleDescription(tip);
    b->setToolTip(accessible);
    b->setAutoDefault(false);
    line->addWidget(b, 0, Qt::AlignVCenter);
    return b;
  };
  const Suggestion copy = s;
  if (s.action == kTuneAction && s.edits.empty()) {
    QPushButton* tune =
        button(tr("Open Tune"), "tune", tr("Open the Tune page: %1").arg(words_text));
    connect(tune, &QPushButton::clicked, this, &SuggestionList::tuneRequested);
  } else {
    QPushButton* apply = button(tr("Apply"), "apply", tr("Apply: %1").arg(words_text));
    QPushButton* tryit =
        button(tr("Try it"), "try", tr("Try it (apply and run): %1").arg(words_text));
    connect(apply, &QPushButton::clicked, this, [this, copy] { emit applyRequested(copy); });
    connect(tryit, &QPushButton::clicked, this, [this, copy] { emit tryRequested(copy); });
  }
  rows_->addWidget(row);
  row_widgets_.push_back(row);
}

void SuggestionList::setComparison(const QString& headline, const Verdict& before,
                                   const Verdict& after) {
  comparison_->setText(headline + "\n" + tr("Before:") + "\n" + reasonLines(before) + "\n" +
                       tr("After:") + "\n" + reasonLines(after));
  comparison_->show();
}

void SuggestionList::clearComparison() {
  comparison_->clear();
  comparison_->hide();
}

QString SuggestionList::comparisonShown() const {
  return comparison_->isVisible() || !comparison_->text().isEmpty() ? comparison_->text()
                                                                    : QString();
}

QPushButton* SuggestionList::button(const std::string& id, const QString& kind) const {
  return findChild<QPushButton*>(qs(id) + "_" + kind);
}

}  // namespace kjosim::ui
