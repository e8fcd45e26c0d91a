// Keeps single-key shortcuts (Space = start/pause, F / W = chart views) away from a user who is
// typing or operating a control: while the focus is on a widget that uses such a key itself (a
// text field, spin box, combo box, table, slider, or a button, which Space clicks), the key goes
// to that widget and the window's shortcut does not fire. A button, check box or drop-down that
// got the focus from a mouse click (not from Tab) leaves the keys to the shortcuts: after
// clicking "Whole run" or picking a speed, Space pauses or starts as the user expects. Keys with
// Ctrl, Alt or Meta, and function keys (Esc and F12 stop the run from anywhere), are left to the
// shortcuts.
//
// Implementation: an application event filter that accepts the QEvent::ShortcutOverride of such
// a key when the focus widget is inside `window` and takes keys; Qt then delivers the key press
// to the focus widget instead of triggering the shortcut. UI thread only.
#pragma once

#include <QObject>

class QKeyEvent;
class QWidget;

namespace kjosim::ui {

class TypingGuard : public QObject {
  Q_OBJECT

 public:
  /// Installs itself on the application; removed when destroyed (with the window).
  explicit TypingGuard(QWidget* window);
  /// Does `widget` use unmodified printable keys (and Space) itself? Text fields and spin boxes
  /// always; buttons, check boxes, drop-downs and views unless they were focused by the mouse.
  static bool takesTyping(const QWidget* widget, Qt::FocusReason reason = Qt::TabFocusReason);
  /// Is this key event an unmodified printable key or Space?
  static bool isTypingKey(const QKeyEvent* event);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* window_;
  Qt::FocusReason focus_reason_ = Qt::OtherFocusReason;  // of the last focus-in in window_
};

}  // namespace kjosim::ui
