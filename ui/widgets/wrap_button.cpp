#include "ui/widgets/wrap_button.h"

#include <QStyleOptionButton>
#include <QStylePainter>
#include <algorithm>

namespace kjosim::ui {

namespace {
constexpr int kFlags = Qt::AlignCenter | Qt::TextWordWrap | Qt::TextShowMnemonic;
}  // namespace

WrapButton::WrapButton(const QString& text, QWidget* parent) : QPushButton(text, parent) {
  // Not Fixed in height: a fixed button keeps its one line's height (sizeHint) in the taller
  // room its layout gives it for two, and cuts the words.
  QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Minimum);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
}

QSize WrapButton::sizeForText(const QSize& text_px) const {
  QStyleOptionButton option;
  initStyleOption(&option);
  return style()->sizeFromContents(QStyle::CT_PushButton, &option, text_px, this);
}

int WrapButton::textWidth(int button_width_px) const {
  // The style's padding around the text: a button's width less that of its text's.
  const int padding_px = sizeForText(QSize(0, fontMetrics().height())).width();
  return std::max(1, button_width_px - padding_px);
}

QSize WrapButton::sizeHint() const {
  return sizeForText(fontMetrics().size(Qt::TextShowMnemonic, text()));
}

QSize WrapButton::minimumSizeHint() const {
  int widest_word_px = 0;
  for (const QString& word : text().split(' ', Qt::SkipEmptyParts))
    widest_word_px =
        std::max(widest_word_px, fontMetrics().size(Qt::TextShowMnemonic, word).width());
  return sizeForText(QSize(widest_word_px, fontMetrics().height()));
}

int WrapButton::heightForWidth(int width_px) const {
  const QRect lines_px =
      fontMetrics().boundingRect(QRect(0, 0, textWidth(width_px), 100000), kFlags, text());
  return sizeForText(lines_px.size()).height();
}

void WrapButton::paintEvent(QPaintEvent*) {
  QStylePainter painter(this);
  QStyleOptionButton option;
  initStyleOption(&option);
  const QString words = option.text;
  option.text.clear();
  painter.drawControl(QStyle::CE_PushButton, option);  // the bevel and the focus frame
  const QRect room = style()->subElementRect(QStyle::SE_PushButtonContents, &option, this);
  painter.drawItemText(room, kFlags, option.palette, isEnabled(), words, QPalette::ButtonText);
}

}  // namespace kjosim::ui
