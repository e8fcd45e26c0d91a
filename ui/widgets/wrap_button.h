// A push button whose words wrap onto more lines when its column is narrower than its text: a
// QPushButton is as wide as its text in one line, so a longer language's button widened a page
// that cannot scroll sideways (the Compare tab) and cut what stood beside it. In one line
// whenever the text fits, as a QPushButton draws it; its minimum width is its longest word's.
//
// UI thread only, as every widget.
#pragma once

#include <QPushButton>

namespace kjosim::ui {

class WrapButton : public QPushButton {
  Q_OBJECT

 public:
  explicit WrapButton(const QString& text, QWidget* parent = nullptr);

  QSize sizeHint() const override;         // the text in one line
  QSize minimumSizeHint() const override;  // its longest word, one line high
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int width_px) const override;  // the lines the text takes at that width

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QSize sizeForText(const QSize& text_px) const;  // the button around that text
  int textWidth(int button_width_px) const;       // room for the text in a button that wide
};

}  // namespace kjosim::ui
