#include "ui/widgets/keyboard_rules.h"

#include <QApplication>
#include <QEvent>
#include <QTableView>

namespace kjosim::ui {

namespace {

class KeyboardRules : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    // Polish comes once per widget, before it is first shown, after its constructor (which may
    // have set its own tab navigation): the rule has the last word.
    if (event->type() == QEvent::Polish) {
      if (auto* table = qobject_cast<QTableView*>(watched)) table->setTabKeyNavigation(false);
    }
    return QObject::eventFilter(watched, event);
  }
};

}  // namespace

void installKeyboardRules() {
  static KeyboardRules* rules = nullptr;
  if (rules) return;
  rules = new KeyboardRules(qApp);
  qApp->installEventFilter(rules);
}

}  // namespace kjosim::ui
