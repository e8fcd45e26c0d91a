#include "ui/widgets/typing_guard.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace kjosim::ui {

TypingGuard::TypingGuard(QWidget* window) : QObject(window), window_(window) {
  qApp->installEventFilter(this);
}

bool TypingGuard::takesTyping(const QWidget* w, Qt::FocusReason reason) {
  if (!w || !w->isEnabled()) return false;
  if (const auto* e = qobject_cast<const QLineEdit*>(w)) return !e->isReadOnly();
  if (qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QTextEdit*>(w) ||
      qobject_cast<const QPlainTextEdit*>(w))
    return true;
  const bool operated =
      qobject_cast<const QComboBox*>(w) || qobject_cast<const QAbstractItemView*>(w) ||
      qobject_cast<const QAbstractSlider*>(w) || qobject_cast<const QAbstractButton*>(w);
  return operated && reason != Qt::MouseFocusReason;
}

bool TypingGuard::isTypingKey(const QKeyEvent* e) {
  const Qt::KeyboardModifiers mods =
      e->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier);
  if (mods != Qt::NoModifier) return false;
  if (e->key() == Qt::Key_Space) return true;
  const QString text = e->text();
  return !text.isEmpty() && text.at(0).isPrint();
}

bool TypingGuard::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::FocusIn) {
    auto* w = qobject_cast<QWidget*>(watched);
    if (w && w->window() == window_) focus_reason_ = static_cast<QFocusEvent*>(event)->reason();
  } else if (event->type() == QEvent::ShortcutOverride) {
    auto* w = qobject_cast<QWidget*>(watched);
    auto* key = static_cast<QKeyEvent*>(event);
    if (w && w == QApplication::focusWidget() && w->window() == window_ &&
        takesTyping(w, focus_reason_) && isTypingKey(key)) {
      event->accept();  // the focus widget gets the key press; no shortcut fires
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace kjosim::ui
