#include "ui/widgets/toolbar_fitter.h"

#include <QAction>
#include <QEvent>
#include <QLabel>
#include <QLayout>
#include <QTimer>
#include <QToolBar>
#include <QVariant>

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
        w += item->sizeHint().width();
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
    if (auto* label = qobject_cast<QLabel*>(bar_->widgetForAction(a))) {
      if (label->property("compactHide").toBool()) a->setVisible(level < 2);
    }
  }
}

void ToolBarFitter::refit() {
  if (fitting_) return;
  fitting_ = true;
  const int available = bar_->width();
  int level = 0;
  for (; level < 2; ++level) {
    apply(level);
    if (widthNeeded() <= available) break;
  }
  apply(level);
  fitting_ = false;
}

}  // namespace kjosim::ui
