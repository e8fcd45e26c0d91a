// The overlay labels of the tuning's nominal runs: the Tune page gives them to its comparison
// runs, and the charts draw a run with one of them in the tuning's own look (not a controller's
// colour). Here, below both, so neither includes the other.
//
// Plain values and a pure function: any thread.
#pragma once

#include <QString>

namespace kjosim::ui {

inline const QString kBeforeTuningLabel = "before tuning";
inline const QString kTunedLabel = "tuned";
/// A failed or cancelled tuning's best set is not called tuned.
inline const QString kFailedTuningBestSetLabel =
    "best set found (tuning failed: no set passes every check)";
inline const QString kCancelledTuningBestSetLabel = "best set so far (tuning cancelled)";

/// The label is one of a tuning that did not pass (drawn unlike a tuned set).
inline bool isUntunedBestSetLabel(const QString& label) {
  return label.startsWith("best set ") && label.contains("(tuning ");
}

}  // namespace kjosim::ui
