#include "ui/rehearse/study_heat_map.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLinearGradient>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/widgets/combo_fit.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

std::vector<GridPassCount> gridPassCounts(const Study& st,
                                          const std::vector<MemberResult>& results) {
  std::vector<GridPassCount> out(static_cast<std::size_t>(st.gridPoints()));
  for (const MemberResult& r : results) {
    if (!r.ran()) continue;
    GridPassCount& c = out[static_cast<std::size_t>(r.run / st.members)];
    ++c.runs;
    if (r.level == VerdictLevel::Ok) ++c.ok;
  }
  return out;
}

QColor passRateColour(double rate) {
  // Vermillion -> yellow -> bluish green (Okabe-Ito): the verdict colours at the ends.
  const QColor a = palette::kVermillion, b = palette::kYellow, c = palette::kGreen;
  const double r = std::clamp(rate, 0.0, 1.0);
  const QColor& from = r < 0.5 ? a : b;
  const QColor& to = r < 0.5 ? b : c;
  const double f = r < 0.5 ? r / 0.5 : (r - 0.5) / 0.5;
  auto mix = [f](int x, int y) { return static_cast<int>(std::lround(x + f * (y - x))); };
  return QColor(mix(from.red(), to.red()), mix(from.green(), to.green()),
                mix(from.blue(), to.blue()));
}

/// Paints the cells, their labels, the axis values and the colour scale.
class HeatMapCanvas final : public QWidget {
 public:
  explicit HeatMapCanvas(StudyHeatMap* owner) : QWidget(owner), owner_(owner) {
    setObjectName("heatMapCanvas");
    setMinimumHeight(120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }
  QSize sizeHint() const override {
    const int rows = std::max(1, owner_->rows());
    return {360, 60 + rows * 40 + legendHeight()};
  }
  /// The cell rectangles' area.
  QRect cellArea() const {
    const QFontMetrics fm(font());
    int row_label_w = 0;
    for (int r = 0; r < owner_->rows(); ++r)
      row_label_w = std::max(row_label_w, fm.horizontalAdvance(rowLabel(r)));
    const int left = row_label_w + 10;
    const int top = fm.height() + 6;  // the row axis title
    const int bottom = 2 * fm.height() + 10 + legendHeight();
    // Cells at most 150 x 64 px: on a wide window the map stays a compact block, read at a glance.
    const int cols = std::max(1, owner_->columns()), rows = std::max(1, owner_->rows());
    const int w = std::clamp(width() - left - 6, 10, cols * 150);
    const int h = std::clamp(height() - top - bottom, 10, rows * 64);
    return QRect(left, top, w, h);
  }
  QRect cellRect(int c, int r) const {
    const QRect a = cellArea();
    const int cols = std::max(1, owner_->columns()), rows = std::max(1, owner_->rows());
    const int x0 = a.left() + c * a.width() / cols, x1 = a.left() + (c + 1) * a.width() / cols;
    const int y0 = a.top() + r * a.height() / rows, y1 = a.top() + (r + 1) * a.height() / rows;
    return QRect(x0, y0, x1 - x0, y1 - y0);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    const QFontMetrics fm(font());
    if (owner_->columns() == 0) {
      p.setPen(palette::kGrey);
      p.drawText(rect(), Qt::AlignCenter, StudyHeatMap::tr("No grid in this study"));
      return;
    }
    const QRect area = cellArea();
    for (int r = 0; r < owner_->rows(); ++r) {
      for (int c = 0; c < owner_->columns(); ++c) {
        const QRect cell = cellRect(c, r).adjusted(1, 1, -1, -1);
        const QColor fill = passRateColour(owner_->cellRate(c, r));
        p.fillRect(cell, fill);
        const double lum = 0.299 * fill.red() + 0.587 * fill.green() + 0.114 * fill.blue();
        p.setPen(lum < 120 ? Qt::white : Qt::black);
        p.drawText(cell, Qt::AlignCenter | Qt::TextWordWrap, owner_->cellText(c, r));
        if (owner_->cellGridPoint(c, r) == owner_->current_) {
          p.setPen(QPen(Qt::black, 2.5));
          p.drawRect(cell.adjusted(1, 1, -1, -1));
        }
      }
      p.setPen(Qt::black);
      const QRect row = cellRect(0, r);
      p.drawText(QRect(0, row.top(), area.left() - 6, row.height()),
                 Qt::AlignRight | Qt::AlignVCenter, rowLabel(r));
    }
    for (int c = 0; c < owner_->columns(); ++c) {
      const QRect col = cellRect(c, 0);
      p.drawText(QRect(col.left(), area.bottom() + 3, col.width(), fm.height()), Qt::AlignCenter,
                 owner_->axisValueText(owner_->columnAxis(), c));
    }
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.drawText(QRect(area.left(), area.bottom() + 4 + fm.height(), area.width(), fm.height()),
               Qt::AlignCenter, axisTitle(owner_->columnAxis()) + QString::fromUtf8("  →"));
    if (owner_->rowAxis() >= 0)
      p.drawText(QRect(0, 0, width(), fm.height() + 2), Qt::AlignLeft | Qt::AlignVCenter,
                 axisTitle(owner_->rowAxis()) + QString::fromUtf8("  ↓"));
    p.setFont(font());
    // The colour scale.
    const int ly = area.bottom() + 2 * fm.height() + 12;
    const QRect bar(area.left(), ly + fm.height() + 2, std::min(area.width(), 240), 10);
    p.drawText(QRect(area.left(), ly, width() - area.left(), fm.height()),
               Qt::AlignLeft | Qt::AlignVCenter,
               StudyHeatMap::tr("Pass rate (share of OK runs at the point)"));
    QLinearGradient g(bar.topLeft(), bar.topRight());
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) g.setColorAt(s, passRateColour(s));
    p.fillRect(bar, g);
    p.setPen(palette::kGrey);
    p.drawRect(bar);
    p.setPen(Qt::black);
    for (double s : {0.0, 0.5, 1.0}) {
      const int x = bar.left() + static_cast<int>(s * bar.width());
      const QString t = QString("%1 %").arg(static_cast<int>(s * 100));
      const int w = fm.horizontalAdvance(t);
      p.drawText(std::clamp(x - w / 2, 0, width() - w), bar.bottom() + fm.ascent() + 2, t);
    }
  }
  void mousePressEvent(QMouseEvent* event) override {
    for (int r = 0; r < owner_->rows(); ++r) {
      for (int c = 0; c < owner_->columns(); ++c) {
        if (cellRect(c, r).contains(event->pos())) {
          const long long g = owner_->cellGridPoint(c, r);
          owner_->setCurrentGridPoint(g);
          emit owner_->gridPointChosen(g);
          return;
        }
      }
    }
  }

 private:
  int legendHeight() const { return 2 * QFontMetrics(font()).height() + 16; }
  QString rowLabel(int r) const {
    return owner_->rowAxis() < 0 ? QString() : owner_->axisValueText(owner_->rowAxis(), r);
  }
  QString axisTitle(int axis) const {
    return fieldLabel(QString::fromStdString(owner_->axes_[static_cast<std::size_t>(axis)].name));
  }
  StudyHeatMap* owner_;
};

StudyHeatMap::StudyHeatMap(QWidget* parent) : QWidget(parent) {
  column_box_ = new QComboBox(this);
  column_box_->setObjectName("heatMapColumns");
  column_box_->setToolTip(tr("The grid setting across (columns)"));
  row_box_ = new QComboBox(this);
  row_box_->setObjectName("heatMapRows");
  row_box_->setToolTip(tr("The grid setting down (rows)"));
  for (QComboBox* box : {column_box_, row_box_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(24);
  }
  auto* form = new QFormLayout();
  form->setContentsMargins(4, 0, 4, 0);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);  // not 1500 px wide
  form->addRow(tr("Across"), column_box_);
  form->addRow(tr("Down"), row_box_);
  fixed_layout_ = new QGridLayout();
  fixed_layout_->setContentsMargins(4, 0, 4, 0);
  canvas_ = new HeatMapCanvas(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addLayout(form);
  layout->addLayout(fixed_layout_);
  layout->addWidget(canvas_, 1);
  auto swap_if_same = [this](QComboBox* changed, QComboBox* other, int previous) {
    // The two map axes always differ: choosing the other box's axis swaps them.
    if (changed->currentData() == other->currentData() && previous >= 0) {
      filling_ = true;
      other->setCurrentIndex(other->findData(previous));
      filling_ = false;
    }
  };
  connect(column_box_, &QComboBox::currentIndexChanged, this, [this, swap_if_same] {
    if (filling_) return;
    swap_if_same(column_box_, row_box_, column_box_->property("previous").toInt());
    column_box_->setProperty("previous", columnAxis());
    row_box_->setProperty("previous", rowAxis());
    rebuildFixedBoxes();
  });
  connect(row_box_, &QComboBox::currentIndexChanged, this, [this, swap_if_same] {
    if (filling_) return;
    swap_if_same(row_box_, column_box_, row_box_->property("previous").toInt());
    column_box_->setProperty("previous", columnAxis());
    row_box_->setProperty("previous", rowAxis());
    rebuildFixedBoxes();
  });
  clearMap();
}

void StudyHeatMap::clearMap() {
  axes_.clear();
  counts_.clear();
  current_ = -1;
  filling_ = true;
  column_box_->clear();
  row_box_->clear();
  filling_ = false;
  rebuildFixedBoxes();
}

void StudyHeatMap::showResults(const Study& study, const std::vector<MemberResult>& results) {
  axes_ = study.grid;
  counts_ = gridPassCounts(study, results);
  filling_ = true;
  column_box_->clear();
  row_box_->clear();
  for (int a = 0; a < static_cast<int>(axes_.size()); ++a) {
    const QString label =
        fieldLabel(QString::fromStdString(axes_[static_cast<std::size_t>(a)].name));
    column_box_->addItem(label, a);
    row_box_->addItem(label, a);
  }
  // The first two axes of the file: the first across, the second down.
  column_box_->setCurrentIndex(0);
  row_box_->setCurrentIndex(axes_.size() > 1 ? 1 : 0);
  row_box_->setEnabled(axes_.size() > 1);
  column_box_->setProperty("previous", columnAxis());
  row_box_->setProperty("previous", rowAxis());
  fitComboPopup(column_box_);
  fitComboPopup(row_box_);
  filling_ = false;
  rebuildFixedBoxes();
}

void StudyHeatMap::setCurrentGridPoint(long long grid_point) {
  current_ = grid_point;
  canvas_->update();
}

int StudyHeatMap::columnAxis() const {
  return column_box_->count() ? column_box_->currentData().toInt() : -1;
}

int StudyHeatMap::rowAxis() const {
  return axes_.size() > 1 ? row_box_->currentData().toInt() : -1;
}

int StudyHeatMap::columns() const {
  return columnAxis() < 0 ? 0
                          : static_cast<int>(axes_[static_cast<std::size_t>(columnAxis())].size());
}

int StudyHeatMap::rows() const {
  if (columnAxis() < 0) return 0;
  return rowAxis() < 0 ? 1 : static_cast<int>(axes_[static_cast<std::size_t>(rowAxis())].size());
}

QComboBox* StudyHeatMap::fixedValueBox(int axis) const {
  return axis >= 0 && axis < static_cast<int>(fixed_boxes_.size())
             ? fixed_boxes_[static_cast<std::size_t>(axis)]
             : nullptr;
}

QWidget* StudyHeatMap::canvas() const {
  return canvas_;
}

QString StudyHeatMap::axisValueText(int axis, int index) const {
  const StudyGridAxis& a = axes_[static_cast<std::size_t>(axis)];
  if (a.choice)
    return choiceLabel(QString::fromStdString(a.name),
                       QString::fromStdString(a.tokens[static_cast<std::size_t>(index)]));
  return QLocale().toString(a.values[static_cast<std::size_t>(index)], 'g', 6);
}

std::vector<int> StudyHeatMap::fixedIndices() const {
  std::vector<int> idx(axes_.size(), 0);
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    if (fixed_boxes_.size() > a && fixed_boxes_[a]) idx[a] = fixed_boxes_[a]->currentIndex();
  }
  return idx;
}

long long StudyHeatMap::cellGridPoint(int column, int row) const {
  std::vector<int> idx = fixedIndices();
  if (columnAxis() < 0) return -1;
  idx[static_cast<std::size_t>(columnAxis())] = column;
  if (rowAxis() >= 0) idx[static_cast<std::size_t>(rowAxis())] = row;
  // The cartesian product with the last axis varying fastest (study.h).
  long long g = 0;
  for (std::size_t a = 0; a < axes_.size(); ++a)
    g = g * static_cast<long long>(axes_[a].size()) + idx[a];
  return g;
}

double StudyHeatMap::cellRate(int column, int row) const {
  const long long g = cellGridPoint(column, row);
  return g < 0 ? 0.0 : counts_[static_cast<std::size_t>(g)].rate();
}

QString StudyHeatMap::cellText(int column, int row) const {
  const long long g = cellGridPoint(column, row);
  if (g < 0) return QString();
  const GridPassCount& c = counts_[static_cast<std::size_t>(g)];
  if (c.runs == 0) return QString::fromUtf8("—");
  return QString("%1 %\n%2/%3").arg(std::lround(100.0 * c.rate())).arg(c.ok).arg(c.runs);
}

QRect StudyHeatMap::cellRect(int column, int row) const {
  return canvas_->cellRect(column, row);
}

QPoint StudyHeatMap::cellCentre(int column, int row) const {
  return canvas_->cellRect(column, row).center();
}

void StudyHeatMap::rebuildFixedBoxes() {
  // Keep the chosen values of axes that stay fixed.
  std::vector<int> keep = fixedIndices();
  for (QComboBox* b : fixed_boxes_) delete b;
  for (QLabel* l : fixed_labels_) delete l;
  fixed_boxes_.assign(axes_.size(), nullptr);
  fixed_labels_.clear();
  int row = 0;
  for (int a = 0; a < static_cast<int>(axes_.size()); ++a) {
    if (a == columnAxis() || a == rowAxis()) continue;
    auto* label = new QLabel(tr("%1 at").arg(fieldLabel(
                                 QString::fromStdString(axes_[static_cast<std::size_t>(a)].name))),
                             this);
    auto* box = new QComboBox(this);
    box->setObjectName(QString("heatMapAt%1").arg(a));
    for (int i = 0; i < static_cast<int>(axes_[static_cast<std::size_t>(a)].size()); ++i)
      box->addItem(axisValueText(a, i));
    box->setCurrentIndex(std::clamp(
        keep.size() > static_cast<std::size_t>(a) ? keep[static_cast<std::size_t>(a)] : 0, 0,
        box->count() - 1));
    fitComboPopup(box);
    connect(box, &QComboBox::currentIndexChanged, canvas_, qOverload<>(&QWidget::update));
    fixed_layout_->addWidget(label, row, 0);
    fixed_layout_->addWidget(box, row++, 1);
    fixed_boxes_[static_cast<std::size_t>(a)] = box;
    fixed_labels_.push_back(label);
  }
  canvas_->updateGeometry();
  canvas_->update();
}

}  // namespace kjosim::ui
