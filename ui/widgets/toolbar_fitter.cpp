#include "ui/widgets/toolbar_fitter.h"

#include <QAbstractButton>
#include <QAction>
#include <QEvent>
#include <QLabel>
#include <QLayout>
#include <QTimer>
#include <QToolBar>
#include <QVariant>
#include <algorithm>

namespace kjosim::ui {

ToolBarFitter::ToolBarFitter(QToolBar* bar) : QObject(bar), bar_(bar) {
  bar_->installEventFilter(this);
  QTimer::singleShot(0, this, &ToolBarFitter::refit);  // once every item has been added
}

bool ToolBarFitter::eventFilter(QObject* watched, QEvent* event) {
  if (watched == bar_ && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
    refit();
  return QObject::eventFilter(watched, event);
}

int ToolBarFitter::widthNeeded() const {
  // The width of every item side by side (the layout's hint counts hidden-by-overflow items).
  int w = 0;
  const QMargins m = bar_->contentsMargins();
  w += m.left() + m.right();
  if (QLayout* l = bar_->layout()) {
    const QMargins lm = l->contentsMargins();
    w += lm.left() + lm.right();
    int n = 0;
    for (QAction* a : bar_->actions()) {
      if (!a->isVisible()) continue;
      if (QWidget* item = bar_->widgetForAction(a)) {
        // As the layout sizes it: a fixed-width item (the state chip) takes its fixed width.
        const int min_w = item->minimumWidth();
        w += std::clamp(item->sizeHint().width(), min_w, std::max(min_w, item->maximumWidth()));
        ++n;
      }
    }
    w += std::max(0, n - 1) * l->spacing();
  }
  return w + 4;  // the handle-less bar's frame
}

void ToolBarFitter::apply(int level) {
  level_ = level;
  bar_->setToolButtonStyle(level >= 1 ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextBesideIcon);
  for (QAction* a : bar_->actions()) {
    QWidget* item = bar_->widgetForAction(a);
    if (auto* label = qobject_cast<QLabel*>(item)) {
      if (label->property("compactHide").toBool()) a->setVisible(level < 2);
    }
    if (auto* button = qobject_cast<QAbstractButton*>(item)) {
      if (!button->property("compactText").toBool()) continue;
      if (level >= 3 && !button->text().isEmpty()) {
        button->setProperty("fullText", button->text());
        button->setText(QString());
      } else if (level < 3 && button->text().isEmpty()) {
        button->setText(button->property("fullText").toString());
      }
    }
  }
}

void ToolBarFitter::refit() {
  if (fitting_) return;
  fitting_ = true;
  const int available = bar_->width();
  int level = 0;
  for (; level < kMostCompact; ++level) {
    apply(level);
    if (widthNeeded() <= available) break;
  }
  apply(level);
  fitting_ = false;
}

}  // namespace kjosim::ui
