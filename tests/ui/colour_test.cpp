// Colour never carries meaning alone, and the colours the charts do use stay apart for the
// colour blind: every two lines one chart draws in the same dash (its traces and the reference
// lines it names in its legend) differ by at least kMinDeltaE (CIE76, in CIELAB) under a
// simulation of protanopia, deuteranopia and tritanopia (Machado, Oliveira and Fernandes 2009,
// severity 1, applied to linear sRGB), and the verdict's colours come with a symbol and a word.
#include <catch2/catch.hpp>

#include <QColor>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "ui/run/chart_table.h"
#include "ui/run/verdict_banner.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;
using Lab = std::array<double, 3>;

struct Vision {
  const char* name;
  Matrix m;
};
constexpr Vision kVisions[] = {
    {"full colour vision", {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}},
    {"protanopia",
     {{{0.152286, 1.052583, -0.204868},
       {0.114503, 0.786281, 0.099216},
       {-0.003882, -0.048116, 1.051998}}}},
    {"deuteranopia",
     {{{0.367322, 0.860646, -0.227968},
       {0.280085, 0.672501, 0.047413},
       {-0.011820, 0.042940, 0.968881}}}},
    {"tritanopia",
     {{{1.255528, -0.076749, -0.178779},
       {-0.078411, 0.930809, 0.147602},
       {0.004733, 0.691367, 0.303900}}}},
};
/// Two lines further apart than this read as two colours (a just noticeable difference is ~2.3;
/// the Okabe–Ito palette's closest pair in a chart, under tritanopia, is ~16).
constexpr double kMinDeltaE = 15.0;

double linear(int channel_0_255) {
  const double c = channel_0_255 / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// The colour as a person with `vision` sees it, in CIELAB (D65).
Lab seen(const QColor& colour, const Vision& vision) {
  const std::array<double, 3> rgb = {linear(colour.red()), linear(colour.green()),
                                     linear(colour.blue())};
  std::array<double, 3> s{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s[i] += vision.m[i][j] * rgb[j];
    s[i] = std::clamp(s[i], 0.0, 1.0);
  }
  const double x = (0.4124 * s[0] + 0.3576 * s[1] + 0.1805 * s[2]) / 0.95047;
  const double y = 0.2126 * s[0] + 0.7152 * s[1] + 0.0722 * s[2];
  const double z = (0.0193 * s[0] + 0.1192 * s[1] + 0.9505 * s[2]) / 1.08883;
  auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

double deltaE(const QColor& a, const QColor& b, const Vision& vision) {
  const Lab p = seen(a, vision), q = seen(b, vision);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

struct Line {
  std::string what;
  QColor colour;
  Qt::PenStyle style;
};

}  // namespace

TEST_CASE("the simulation tells a classic red-green pair apart only with full colour vision",
          "[accessibility]") {
  const QColor red(204, 0, 0), green(0, 153, 0);
  CHECK(deltaE(red, green, kVisions[0]) > 100.0);
  CHECK(deltaE(red, green, kVisions[2]) < kMinDeltaE);  // deuteranopia: one colour
}

TEST_CASE("the lines of every chart stay apart under colour-blind vision, or differ in dash",
          "[accessibility]") {
  int pairs = 0;
  for (const ChartSpec& chart : defaultCharts()) {
    std::vector<Line> lines;
    for (const TraceSpec& t : chart.traces)
      lines.push_back({"trace " + std::to_string(static_cast<int>(t.channel)), t.color, t.style});
    for (const ReferenceLineSpec& l : chart.lines) {
      if (l.in_legend) lines.push_back({"line " + l.name.toStdString(), l.color, Qt::DotLine});
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        if (lines[i].style != lines[j].style) continue;  // the dash tells them apart
        ++pairs;
        for (const Vision& v : kVisions) {
          INFO(chart.title.toStdString()
               << ": " << lines[i].what << " and " << lines[j].what << ", " << v.name);
          CHECK(deltaE(lines[i].colour, lines[j].colour, v) >= kMinDeltaE);
        }
      }
    }
  }
  CHECK(pairs >= 10);  // the estimates' five lines alone give 10
}

TEST_CASE("a verdict's colour always comes with its symbol and its word", "[accessibility]") {
  for (const VerdictLevel level : {VerdictLevel::Ok, VerdictLevel::Caution, VerdictLevel::NotOk}) {
    // The chip: "✔ OK", "⚠ CAUTION", "✖ NOT OK", a symbol then the word, on its colour.
    const QString chip = verdictChipText(level);
    INFO(chip.toStdString());
    CHECK(verdictColours(level).chip_bg.isValid());
    REQUIRE(chip.size() > 2);
    CHECK_FALSE(chip.at(0).isLetterOrNumber());
    CHECK(chip.mid(2).trimmed().size() >= 2);
  }
}
