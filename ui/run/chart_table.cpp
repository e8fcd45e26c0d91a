#include "ui/run/chart_table.h"

#include <QCoreApplication>
#include <map>

#include "ui/widgets/language.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {

QString utf8(const char* s) {
  return QString::fromUtf8(s);
}

// The table's words, filed under this file's name for lupdate. A title longer than its chart is
// wide is cut with "…" in the legend, whole in its tooltip (ui/widgets/chart_legend.h).
struct ChartTable {
  Q_DECLARE_TR_FUNCTIONS(ChartTable)
};

ChartSpec& fixedAxis(ChartSpec& c, double lo, double hi, double tick_interval) {
  c.y.fixed_lo = lo;
  c.y.fixed_hi = hi;
  c.y.tick_interval = tick_interval;
  return c;
}

std::vector<ChartSpec> buildCharts() {
  using Ref = ReferenceLineSpec;
  using P = Qt::PenStyle;
  const Ref::Value kConst = Ref::Value::Constant;

  ChartSpec angle = ChartSpec(ChartId::Angle, ChartTable::tr("Knee angle"))
                        .trace({Signal::AngleRef, palette::kBlack, P::DashLine, 1.3, false})
                        .trace({Signal::Angle, palette::kBlue, P::SolidLine, 2.0})
                        .axis(utf8("θ [°]"), YFit::Fixed)
                        .line({kConst, 0.0, ChartTable::tr("stops 0°, 120°"), palette::kGrey})
                        .line({kConst, 120.0, "", palette::kGrey})
                        .at(0, 0)
                        .clinicalAt(0, 0);
  fixedAxis(angle, -5.0, 125.0, 30.0);  // the 0-120 degree range of motion with a little air
  angle.names_comparisons = true;

  ChartSpec error =
      ChartSpec(ChartId::Error, ChartTable::tr("Tracking error  e = θd − θ"))
          .trace({Signal::Error, palette::kBlue})
          .axis(utf8("e [°]"), YFit::Symmetric, 1.0)
          .tooltip(ChartTable::tr("How far the knee is from where the exercise wants it, "
                                  "in degrees: the desired angle\nθd minus the knee's angle "
                                  "θ. Positive: the knee lags behind a bending movement."))
          .at(0, 1)
          .clinicalAt(0, 1);
  error.y.fit_after_startup = true;

  ChartSpec surface =
      ChartSpec(ChartId::Surface, ChartTable::tr("Combined error s (sliding surface)"))
          .trace({Signal::Surface, palette::kBlue})
          .axis("s [rad/s]", YFit::Symmetric, 0.05)
          .at(1, 0);
  surface.reaching_markers = true;

  ChartSpec estimates =
      ChartSpec(ChartId::Estimates, ChartTable::tr("What the controller learned (estimates)"))
          .trace({Signal::Psi1, palette::kBlue})
          .trace({Signal::Psi2, palette::kOrange})
          .trace({Signal::Psi3, palette::kGreen})
          .trace({Signal::Psi4, palette::kPurple})
          .trace({Signal::Psi5, palette::kSkyBlue})
          .axis(utf8("ψ̂ [A; ψ̂₁ A·s/rad]"), YFit::Free, 0.5)
          .tooltip(ChartTable::tr(
              "ψ̂ (\"psi hat\") are the controller's running estimates of what it does not know "
              "about\nthe leg and the orthosis -- friction, gravity and the patient's own "
              "torque, each divided\nby the motor's torque constant, so in amperes. The "
              "controller learns them during the run\nand uses them to add the current these "
              "effects need. They need not settle at the true\nvalues for the knee to track "
              "well."))
          .at(2, 0);
  estimates.y.title_extended = utf8("ψ̂ [A; ψ̂₁ A·s/rad; ψ̂₅ A·s²/rad]");
  estimates.readout_group = "estimates";  // no combining hat: it fell on a neighbour at 1024 px

  // The clinical view's current: |i| as a share of the drive's limit, the clinical limits'
  // own unit (max_current_percent), so "how hard the motor works" reads without knowing i_max.
  ChartSpec effort =
      ChartSpec(ChartId::Effort, ChartTable::tr("Motor effort"))
          .trace({Signal::Current, palette::kBlue, P::SolidLine, 1.5, true, true,
                  ChartTable::tr("effort")})
          .axis(ChartTable::tr("effort [% of limit]"), YFit::Fixed)
          .line({kConst, 100.0, ChartTable::tr("motor limit 100 %"), palette::kBlack, true})
          .tooltip(ChartTable::tr(
              "How hard the motor works: its current as a share of the drive's limit "
              "(100 % = i_max).\nNear 100 % the motor has nothing left to correct "
              "with; long stretches there mean the\nexercise asks more than the "
              "device can give this patient."))
          .at(-1, -1)
          .clinicalAt(1, 0);
  fixedAxis(effort, 0.0, 110.0, 25.0);

  return {
      angle,
      error,
      surface,
      ChartSpec(ChartId::Current, ChartTable::tr("Motor current i"))
          .trace({Signal::Current, palette::kBlue})
          .axis("i [A]", YFit::CurrentLimit)
          // Black: vermillion is FFOASMC's and PD's comparison colour (the law table).
          .line({Ref::Value::PlusCurrentLimit, 0.0, utf8("±i_max = %1 A"), palette::kBlack, true})
          .line({Ref::Value::MinusCurrentLimit, 0.0, "", palette::kBlack})
          .at(1, 1),
      estimates,
      // docs/model.md §1.2: the patient's own knee torque, a disturbance the controller does
      // not measure.
      ChartSpec(ChartId::HumanTorque, ChartTable::tr("Torques τk, τext"))
          .trace({Signal::HumanTorque, palette::kBlue})
          .trace({Signal::ExternalTorque, palette::kPurple})
          .axis(utf8("τ [N·m]"), YFit::Free, 2.0)
          .tooltip(ChartTable::tr(
                       "The patient's own knee torque τk (the profile's human-torque model: "
                       "effort, tremor,\nspasms, spasticity) and the pushes of the Leg tab τext "
                       "(a drag, Spasm now, Resists / Helps),\nin the direction of the motor's "
                       "positive torque (towards larger θ). The controller measures neither;\n"
                       "the CSV columns are %1 and %2.")
                       .arg(utf8(signalSpec(Signal::HumanTorque).column),
                            utf8(signalSpec(Signal::ExternalTorque).column)))
          .at(2, 1),
      effort,
  };
}

}  // namespace

const std::vector<ChartSpec>& defaultCharts() {
  // Keyed by the language: a table built before the translator was installed (a test's, or a
  // static's) must not keep its English words for the window.
  static std::map<QString, const std::vector<ChartSpec>> tables;
  const QString language = installedLanguage();
  auto it = tables.find(language);
  if (it == tables.end()) it = tables.emplace(language, buildCharts()).first;
  return it->second;
}

QString signalLabel(Signal signal) {
  return QCoreApplication::translate("kjosim::signal", signalSpec(signal).label);
}

const std::vector<const char*>& signalLabelsForTranslation() {
  // The engine has no Qt: its labels are listed here for lupdate, as the engine spells them.
  static const std::vector<const char*> labels = {
      QT_TRANSLATE_NOOP("kjosim::signal", "θd desired"),
      QT_TRANSLATE_NOOP("kjosim::signal", "θ knee"),
      QT_TRANSLATE_NOOP("kjosim::signal", "e"),
      QT_TRANSLATE_NOOP("kjosim::signal", "s"),
      QT_TRANSLATE_NOOP("kjosim::signal", "i"),
      QT_TRANSLATE_NOOP("kjosim::signal", "ψ̂₁ B/km"),
      QT_TRANSLATE_NOOP("kjosim::signal", "ψ̂₂ −τg/km"),
      QT_TRANSLATE_NOOP("kjosim::signal", "ψ̂₃ A/km"),
      QT_TRANSLATE_NOOP("kjosim::signal", "ψ̂₄ −τk/km"),
      QT_TRANSLATE_NOOP("kjosim::signal", "ψ̂₅ M − M̄"),
      QT_TRANSLATE_NOOP("kjosim::signal", "τk"),
      QT_TRANSLATE_NOOP("kjosim::signal", "θm measured"),
      QT_TRANSLATE_NOOP("kjosim::signal", "θ̇m measured"),
      QT_TRANSLATE_NOOP("kjosim::signal", "τext push"),
  };
  return labels;
}

}  // namespace kjosim::ui
