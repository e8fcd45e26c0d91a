// What a fit found, as the identify dialog shows it: the four parameters (J, B, A, τg) with the
// current profile's value, the estimate, its 95 % interval and the unit; the fit's figures (R²,
// residual RMS, condition number, cutoff, samples used and left out by reason); its warnings;
// and a chart of the measured against the predicted current with the residual under it. A
// refusal (what motion the recording lacks) is shown as a plain message instead of all that.
//
// UI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <string>

#include "engine/identify/identify.h"
#include "engine/model/profile.h"

class QLabel;
class QTableWidget;

namespace kjosim::ui {

class LiveChart;

/// "R² 0.998 · residual RMS 0.041 A · …": the fit's figures in one paragraph (dialog and tests).
QString fitFiguresText(const PlantFit& fit);
/// A refusal or a warning of the identification in the language installed (its template found
/// again: identifyTemplates()); the English as it came when no template fits.
QString identifyText(const std::string& english);
/// A number of a fit as the dialog and the report print it: 4 significant digits, "−" for minus,
/// "—" for a value that is not finite.
QString fitNumber(double value);
/// "95 % interval" text of one parameter: "0.31 … 0.33".
QString intervalText(double low, double high);

class IdentifyResults : public QWidget {
  Q_OBJECT

 public:
  explicit IdentifyResults(QWidget* parent = nullptr);

  /// Shows `outcome`; `profile` gives the values the table sets beside the estimates.
  void showOutcome(const IdentifyOutcome& outcome, const Profile& profile);
  /// Nothing shown (a new recording).
  void clear();

  QTableWidget* table() const { return table_; }
  LiveChart* fitChart() const { return fit_chart_; }
  LiveChart* residualChart() const { return residual_chart_; }

 private:
  QLabel* refusal_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* figures_ = nullptr;
  QLabel* warnings_ = nullptr;
  LiveChart* fit_chart_ = nullptr;
  LiveChart* residual_chart_ = nullptr;
  int measured_ = -1, predicted_ = -1, residual_ = -1;  // trace ids
};

}  // namespace kjosim::ui
