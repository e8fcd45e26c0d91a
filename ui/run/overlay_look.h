// How a comparison run is drawn (issue 8 item 15): its colour names the controller, its dash the
// switching function, whatever order the runs were added in; the tuning's own runs have their
// own look. And the words for both, in the language installed: the report names each line so
// ("rötliches Purpur, gestrichelt"), and a tuning run's legend name ("before tuning").
//
// UI thread (the words read the installed translator).
#pragma once

#include <QColor>
#include <QString>
#include <vector>

namespace kjosim::ui {

struct OverlayLook {
  QColor color;
  Qt::PenStyle style = Qt::DashLine;
  QString words;  // "reddish purple, dotted": how the report names the line
};

/// The look of the comparison run labelled `label` (controllerLabel(): "ITSMC, sign", or a
/// tuning label of tuning_overlay_labels.h).
OverlayLook overlayLook(const QString& label);

/// The name a legend, the readout and the report show for an overlay label: a tuning run's
/// label in the language installed, a controller's label as it is.
QString overlayDisplayName(const QString& label);

/// The colour words of the table of laws and of the tuning's runs, listed for lupdate
/// (ui.channels checks that every law's colour is listed). Any thread (a constant list).
const std::vector<const char*>& overlayColourWordsForTranslation();

}  // namespace kjosim::ui
