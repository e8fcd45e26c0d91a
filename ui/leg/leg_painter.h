// The leg view's drawing (QPainter only, so a PDF gets vectors): the seated patient in the
// sagittal plane like the paper's Fig. 2 (seat, thigh, shank and foot, the orthosis's bars and
// the motor at the knee), the ghost shank at θd, the stops and ranges as arcs, the torques as
// arrows, the values in words. The live view (leg_view.h) and the report's pose strip
// (ui/report/report_poses.cpp) draw through paintLeg(), so the paper shows what the screen does.
//
// LegLayout is the one mapping metres <-> pixels. Its scale and the knee's place depend on the
// scene and the rectangle (and the text's font) only, never on the pose: it fits the whole sweep
// of shank and foot over the stops' range, the thigh, the seat and the text band, so the figure
// never rescales or shifts while the knee moves (nothing moves under the pointer).
//
// Sign convention (docs/model.md §7): a positive torque turns the shank towards flexion (θ
// grows), which on the page is clockwise (the patient faces right). An arrow points that way.
//
// Plain functions; call on the thread that owns the painter (the UI thread for a widget).
#pragma once

#include <QColor>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <optional>

#include "engine/model/leg_geometry.h"
#include "ui/leg/leg_scene.h"

class QPainter;

namespace kjosim::ui {

/// The words a pose is drawn with (made once per pose: a repaint of the same pose formats none).
struct LegTexts {
  QString angle;     // "θ 62.4°  e −1.3°" (e = θd − θ; without θd only θ)
  QString current;   // "i 3.2 A, 40 % of i_max", or "Drive off (emergency stop)"
  QString human;     // "τk 2.1 N·m" ("" when τk is 0 at two decimals)
  QString external;  // "τext 5.0 N·m" ("" when τext is 0 at two decimals)
  QString stops[2];  // "0°", "120°"; "stop 120°" for the stop in contact
  QString ghost;     // "θd", beside the ghost's ankle
};
LegTexts legTexts(const LegScene& scene, const LegPose& pose);

struct LegPaintOptions {
  /// Sets font and its bold twin (made once here, not in every paint).
  void setFont(const QFont& f);
  QFont font;  // every word's font (the layout's text band is two of its lines)
  QFont bold;  // the same, bold: a stop in contact, a high current, the drive off
  /// While dragging: the pointer in the sagittal frame, drawn with the spring line to the ankle.
  std::optional<SagittalPoint> drag_pointer_m;
  /// The pose's words made earlier (legTexts()); nullptr: paintLeg() makes them.
  const LegTexts* texts = nullptr;
};

class LegLayout {
 public:
  LegLayout() = default;
  /// Fits the scene's figure (every pose of it) into `rect` under a text band of two lines of
  /// `font`, centred, aspect kept.
  LegLayout(const LegScene& scene, const QRectF& rect, const QFont& font);

  QPointF toPixel(SagittalPoint p) const;
  SagittalPoint toSagittal(QPointF px) const;
  double pixelsPerMetre() const { return scale_px_per_m_; }
  QPointF knee() const { return toPixel({0.0, 0.0}); }
  QRectF rect() const { return rect_; }
  /// The two text lines' rectangle, at the top of rect().
  QRectF textBand() const { return text_band_; }
  /// The sagittal box every pose is drawn in (x left..right, y bottom..top), metres.
  QRectF figureBox_m() const { return box_m_; }

 private:
  QRectF rect_;
  QRectF text_band_;
  QRectF box_m_;
  double scale_px_per_m_ = 1.0;
  QPointF origin_px_;  // the knee
};

/// An arc arrow around the knee: from the shank's direction at start_theta_rad to the head at
/// end_theta_rad (knee-angle convention: end > start points towards flexion).
struct LegArcArrow {
  bool shown = false;
  double radius_px = 0.0;
  double start_theta_rad = 0.0;
  double end_theta_rad = 0.0;
  QPointF head_px;
  QColor colour;
};

/// The pixel geometry of one pose in a layout: what paintLeg() draws, for tests and hit tests.
struct LegFigure {
  QPointF knee_px, ankle_px, toe_px;
  std::optional<QPointF> ghost_ankle_px;
  LegArcArrow motor;            // km i: |i| / i_max of kFullSweep_rad, calm blue to vermillion
  LegArcArrow human;            // τk, the same scale (km i_max a full sweep), at least 25°
  bool external_shown = false;  // τext at the ankle, tangential, tail at the ankle
  QPointF external_tail_px, external_head_px;
  std::optional<QPointF> drag_pointer_px;
  QPointF stop_mark_px[2];  // the middle of the 0° and the 120° stop's tick
  int stop_hit = -1;        // the stop in contact: 0 the extension stop, 1 the flexion stop
  double stroke_px = 2.0;   // the arrows' pen width
};

/// A full sweep of a torque arrow, rad (270°: a dial; the head never meets its tail).
inline constexpr double kFullSweep_rad = 4.71238898038469;

LegFigure legFigure(const LegLayout& layout, const LegScene& scene, const LegPose& pose,
                    const LegPaintOptions& options);

/// The colour of the motor's arrow at |i| / i_max: bluish calm below 70 %, orange up to 98 %,
/// vermillion at the limit (Okabe-Ito), and the word for it ("", "high", "at the limit").
QColor currentColour(double fraction_of_limit);
QString currentWord(double fraction_of_limit);

/// Draws the pose into layout.rect(), background included: paintLegScene() then paintLegPose().
void paintLeg(QPainter& painter, const LegLayout& layout, const LegScene& scene,
              const LegPose& pose, const LegPaintOptions& options);
/// What no pose changes: the white ground, the seat and the thigh, the free range's and the
/// exercise's arcs and their legend. The view paints it once per size into an image.
void paintLegScene(QPainter& painter, const LegLayout& layout, const LegScene& scene,
                   const LegPaintOptions& options);
/// The pose over the scene: the ghost, the shank and foot, the orthosis and the motor, the stops,
/// the arrows, the words.
void paintLegPose(QPainter& painter, const LegLayout& layout, const LegScene& scene,
                  const LegPose& pose, const LegPaintOptions& options);

}  // namespace kjosim::ui
