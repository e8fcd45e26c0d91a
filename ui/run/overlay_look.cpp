#include "ui/run/overlay_look.h"

#include <QCoreApplication>
#include <tuple>
#include <utility>

#include "engine/control/control_law.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"
#include "ui/widgets/tuning_overlay_labels.h"

namespace kjosim::ui {

namespace {

constexpr const char* kContext = "OverlayLook";

QString words(const char* text) {
  return QCoreApplication::translate(kContext, text);
}

QString colourAndDash(const QString& colour, const char* dash) {
  return QCoreApplication::translate(kContext, "%1, %2", "colour, dash").arg(colour, words(dash));
}

}  // namespace

const std::vector<const char*>& overlayColourWordsForTranslation() {
  static const std::vector<const char*> list = {
      QT_TRANSLATE_NOOP("OverlayLook", "vermillion"),
      QT_TRANSLATE_NOOP("OverlayLook", "reddish purple"),
      QT_TRANSLATE_NOOP("OverlayLook", "sky blue"),
      QT_TRANSLATE_NOOP("OverlayLook", "dark yellow"),
      QT_TRANSLATE_NOOP("OverlayLook", "grey"),
      QT_TRANSLATE_NOOP("OverlayLook", "bluish green"),
  };
  return list;
}

OverlayLook overlayLook(const QString& label) {
  // The tuning's nominal runs (tune_panel.h): before in grey dashes, tuned in a solid bluish
  // green, so neither reads as a controller comparison (the "reached" marker's green is a
  // vertical line on the surface chart only); the best set of a failed tuning is dashed green.
  if (label == kBeforeTuningLabel)
    return {palette::kGrey, Qt::DashLine,
            colourAndDash(words("grey"), QT_TRANSLATE_NOOP("OverlayLook", "dashed"))};
  if (label == kTunedLabel) {
    return {palette::kGreen, Qt::SolidLine,
            colourAndDash(words("bluish green"), QT_TRANSLATE_NOOP("OverlayLook", "solid"))};
  }
  if (isUntunedBestSetLabel(label)) {
    return {palette::kGreen, Qt::DashLine,
            colourAndDash(words("bluish green"), QT_TRANSLATE_NOOP("OverlayLook", "dashed"))};
  }
  // label = controllerLabel(): "ITSMC, sign" / "FFOASMC, pseudo-sign, ext.". The colour is the
  // law's (its row of the table of laws), found by the label's first part, the dash by the
  // second (the tokens sign, sat and tanh are the same in every language).
  const QString type = label.section(", ", 0, 0);
  const QString switching = label.section(", ", 1, 1);
  LawChartStyle style = controlLaw(ControllerType::Ffoasmc).chart;
  for (const ControlLawInfo& law : controlLaws()) {
    if (type == QString::fromUtf8(law.label.data(), static_cast<int>(law.label.size())) ||
        type == fieldText(law.label))
      style = law.chart;
  }
  OverlayLook look{QColor(style.red, style.green, style.blue), Qt::DashLine, QString()};
  const char* dash = QT_TRANSLATE_NOOP("OverlayLook", "dashed");
  if (switching == "sign")
    std::tie(look.style, dash) = std::pair(Qt::DotLine, QT_TRANSLATE_NOOP("OverlayLook", "dotted"));
  if (switching == "sat")
    std::tie(look.style, dash) =
        std::pair(Qt::DashDotLine, QT_TRANSLATE_NOOP("OverlayLook", "dash-dot"));
  if (switching == "tanh")
    std::tie(look.style, dash) =
        std::pair(Qt::DashDotDotLine, QT_TRANSLATE_NOOP("OverlayLook", "dash-dot-dot"));
  const std::string colour(style.words);
  look.words = colourAndDash(words(colour.c_str()), dash);
  return look;
}

QString overlayDisplayName(const QString& label) {
  static const char* const tuning[] = {
      QT_TRANSLATE_NOOP("OverlayLook", "before tuning"),
      QT_TRANSLATE_NOOP("OverlayLook", "tuned"),
      QT_TRANSLATE_NOOP("OverlayLook", "best set found (tuning failed: no set passes every check)"),
      QT_TRANSLATE_NOOP("OverlayLook", "best set so far (tuning cancelled)"),
  };
  for (const char* t : tuning) {
    if (label == QLatin1String(t)) return words(t);
  }
  return label;
}

}  // namespace kjosim::ui
