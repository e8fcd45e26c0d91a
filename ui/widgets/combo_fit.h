// Drop-downs that never cut their choices (issue 8 item 15: "…GMFCS II) (b"). A narrow combo
// box may elide its closed text, but its popup list is as wide as the widest choice, and the
// closed box's tooltip names the current choice in full.
//
// UI thread only.
#pragma once

#include <QAbstractItemView>
#include <QComboBox>
#include <QFontMetrics>
#include <algorithm>

namespace kjosim::ui {

/// Call after the items are added (and again after they change).
inline void fitComboPopup(QComboBox* box) {
  const QFontMetrics fm(box->view()->font());
  int widest = 0;
  for (int i = 0; i < box->count(); ++i)
    widest = std::max(widest, fm.horizontalAdvance(box->itemText(i)));
  constexpr int kMarginsAndScrollBar_px = 40;
  box->view()->setMinimumWidth(widest + kMarginsAndScrollBar_px);
  auto tip = [box] {
    if (!box->property("baseToolTip").isValid()) box->setProperty("baseToolTip", box->toolTip());
    const QString base = box->property("baseToolTip").toString();
    box->setToolTip(box->currentText() + (base.isEmpty() ? QString() : "\n\n" + base));
  };
  tip();
  if (!box->property("fitConnected").toBool()) {
    box->setProperty("fitConnected", true);
    QObject::connect(box, &QComboBox::currentIndexChanged, box, tip);
  }
}

}  // namespace kjosim::ui
