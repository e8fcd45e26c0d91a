#include "ui/widgets/job_page.h"

#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>
#include <cmath>

namespace kjosim::ui {

namespace {

/// Sends the wheel of an unfocused widget to the page's scroll bar.
class WheelToPage : public QObject {
 public:
  WheelToPage(QScrollArea* page, QObject* parent) : QObject(parent), page_(page) {}
  bool eventFilter(QObject* watched, QEvent* event) override {
    auto* w = qobject_cast<QWidget*>(watched);
    if (event->type() != QEvent::Wheel || !w || w->hasFocus()) return false;
    QCoreApplication::sendEvent(page_->verticalScrollBar(), event);
    return true;
  }

 private:
  QScrollArea* page_;
};

QLabel* wrappedLabel(QWidget* parent, const QString& name = {}) {
  auto* label = new QLabel(parent);
  if (!name.isEmpty()) label->setObjectName(name);
  label->setWordWrap(true);
  return label;
}

}  // namespace

QString durationWords(double s) {
  if (s < 10.0) return QCoreApplication::translate("JobPage", "%L1 s").arg(s, 0, 'f', 1);
  if (s < 60.0) return QCoreApplication::translate("JobPage", "%L1 s").arg(std::lround(s));
  const long m = std::lround(s) / 60, rest = std::lround(s) % 60;
  return QCoreApplication::translate("JobPage", "%1 min %2 s").arg(m).arg(rest);
}

JobPage::JobPage(QWidget* panel) {
  auto* outer = new QVBoxLayout(panel);
  outer->setContentsMargins(0, 0, 0, 0);
  // One scrolling page: at 1024x700 nothing is clipped, and the result stays near Run.
  scroll_ = new QScrollArea(panel);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  outer->addWidget(scroll_);
  page_ = new QWidget(scroll_);
  scroll_->setWidget(page_);
  layout_ = new QVBoxLayout(page_);
  layout_->setContentsMargins(8, 8, 8, 8);
  layout_->setSpacing(6);
}

QLabel* JobPage::addTitle(const QString& text, QWidget* lead) {
  auto* title = new QLabel(text, page_);
  title->setObjectName("panelTitle");
  // A longer language's title wraps: unbroken, "Für diesen Patienten abstimmen" beside its Back
  // button was the page's minimum width, and the page (no sideways scrolling) cut every line.
  title->setWordWrap(true);
  if (!lead) {
    layout_->addWidget(title);
    return title;
  }
  auto* row = new QHBoxLayout();
  row->addWidget(lead, 0);
  row->addWidget(title, 1);
  layout_->addLayout(row);
  return title;
}

QLabel* JobPage::addText(const QString& text, const QString& name) {
  QLabel* label = wrappedLabel(page_, name);
  label->setText(text);
  layout_->addWidget(label);
  return label;
}

QFormLayout* JobPage::addForm() {
  auto* form = new QFormLayout();
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  // A label too long to sit beside its field goes above it (a longer language's), rather than
  // widen the page past its column.
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  layout_->addLayout(form);
  return form;
}

JobPage::RunControls JobPage::addRunControls(const QString& name, const QString& run_name,
                                             const QString& run_words,
                                             const QString& progress_format) {
  RunControls c;
  auto* buttons = new QHBoxLayout();
  c.run = new QPushButton(run_words, page_);
  c.run->setObjectName(run_name);
  c.cancel = new QPushButton(QCoreApplication::translate("JobPage", "Cancel"), page_);
  c.cancel->setObjectName(name + "Cancel");
  c.cancel->setToolTip(QCoreApplication::translate(
      "JobPage", "Stop it: the work ends within a fraction of a second"));
  buttons->addWidget(c.run, 1);
  buttons->addWidget(c.cancel);
  layout_->addLayout(buttons);
  c.refusal = wrappedLabel(page_, name + "Refusal");
  c.refusal->setTextFormat(Qt::PlainText);
  c.refusal->setStyleSheet("color: #8A3B00; font-weight: bold;");
  layout_->addWidget(c.refusal);
  c.progress = new QProgressBar(page_);
  c.progress->setObjectName(name + "Progress");
  c.progress->setFormat(progress_format);
  c.progress->setRange(0, 1);
  c.progress->setValue(0);
  c.progress->setTextVisible(false);
  layout_->addWidget(c.progress);
  c.progress_text = wrappedLabel(page_, name + "ProgressText");
  layout_->addWidget(c.progress_text);
  return c;
}

JobPage::ResultBox JobPage::addResultBox(const QString& frame_name, const QString& words_name,
                                         QLabel* chip) {
  ResultBox r;
  r.frame = new QFrame(page_);
  r.frame->setObjectName(frame_name);
  r.layout = new QVBoxLayout(r.frame);
  r.layout->setContentsMargins(8, 6, 8, 6);
  r.layout->setSpacing(4);
  r.head_row = new QHBoxLayout();
  r.chip = chip;
  chip->setParent(r.frame);
  r.head_row->addWidget(chip);
  r.headline = wrappedLabel(r.frame);
  QFont bold = r.headline->font();
  bold.setBold(true);
  r.headline->setFont(bold);
  r.head_row->addWidget(r.headline, 1);
  r.layout->addLayout(r.head_row);
  r.words = wrappedLabel(r.frame, words_name);
  r.words->setTextFormat(Qt::PlainText);
  r.words->setTextInteractionFlags(Qt::TextSelectableByMouse);
  r.layout->addWidget(r.words);
  layout_->addWidget(r.frame);
  return r;
}

QLabel* JobPage::addStaleNote(const QString& name) {
  QLabel* note = wrappedLabel(page_, name);
  note->setStyleSheet("color: #7A5B00; font-weight: bold;");
  note->hide();
  layout_->addWidget(note);
  return note;
}

QLabel* JobPage::addActionRow(std::initializer_list<QPushButton*> buttons) {
  QLabel* note = wrappedLabel(page_, "hint");
  if (buttons.size() == 1) {
    auto* row = new QHBoxLayout();
    row->addWidget(*buttons.begin(), 0, Qt::AlignTop);
    row->addWidget(note, 1);
    layout_->addLayout(row);
  } else {
    // Several buttons leave the note too narrow beside them (a word per line): it goes under,
    // and the buttons go one under the other: side by side, a longer language's two buttons
    // were wider than the page's column at 1024 px (the page does not scroll sideways).
    auto* column = new QVBoxLayout();
    for (QPushButton* button : buttons) column->addWidget(button, 0, Qt::AlignLeft);
    layout_->addLayout(column);
    layout_->addWidget(note);
  }
  return note;
}

void JobPage::wheelScrollsPage(std::initializer_list<QWidget*> widgets) {
  auto* wheel = new WheelToPage(scroll_, scroll_);
  for (QWidget* w : widgets) {
    w->setFocusPolicy(Qt::StrongFocus);  // not by the wheel
    w->installEventFilter(wheel);
  }
}

}  // namespace kjosim::ui
