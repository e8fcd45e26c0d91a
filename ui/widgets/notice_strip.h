// The window's notices under the tool bar: the problem banner ("Start is disabled ..."), the
// run notice (emergency stop, falling behind) and the offer to recover an interrupted
// recording. They live in a strip of FIXED height that is always there, so a notice appearing,
// changing or going never moves what is under the pointer (issue 8 item 4: a banner that came
// during a waypoint drag shrank the preview and the point landed at 10.2° instead of 20°).
// Notices sit side by side; each shows what fits in the strip's lines and carries its whole
// text as tooltip.
//
// UI thread only.
#pragma once

#include <QLabel>
#include <QStringList>
#include <QWidget>

class QHBoxLayout;

namespace kjosim::ui {

class NoticeStrip : public QWidget {
  Q_OBJECT

 public:
  /// Lines of text a notice can show inside the strip.
  static constexpr int kLines = 2;
  explicit NoticeStrip(QWidget* parent = nullptr);
  /// Adds a notice widget (shown/hidden by its owner); later ones sit to the right.
  void addNotice(QWidget* notice, int stretch = 1);
  /// The fixed height: kLines lines of the notices' font plus their frame and padding.
  static int stripHeight(const QFont& font);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void updateIdle();
  QHBoxLayout* layout_ = nullptr;
  QLabel* idle_ = nullptr;
  QList<QWidget*> notices_;
};

/// The "Start is disabled" banner: the problems in plain words (problemInWords), as many as fit
/// in NoticeStrip::kLines lines, each line elided to the width, then "… and N more"; the tooltip
/// lists all of them with their file keys (which the CLI prints).
class ProblemBanner : public QLabel {
  Q_OBJECT

 public:
  explicit ProblemBanner(QWidget* parent = nullptr);
  void setProblems(const QStringList& problems);
  /// Every problem in words with its key, one a line (what the tooltip shows).
  QString fullText() const { return full_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void relayoutText();
  QStringList problems_;
  QString full_;
};

}  // namespace kjosim::ui
