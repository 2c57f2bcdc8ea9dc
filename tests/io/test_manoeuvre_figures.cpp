// The manoeuvre figures draw the IMO MSC.137(76) indices where they are measured: the 90° and
// 180° positions at their advance and transfer from the execute position, along and across the
// original heading on the turning side; the dimension arrows as long as the indices; the
// zig-zag's overshoots at their peaks. An index the trial never reached is not drawn. And the
// manoeuvre CSV those figures read.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "trackline/output/csv.hpp"
#include "trackline/output/plot.hpp"

namespace trackline::io {
namespace test_manoeuvre_figures {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double missing = std::numeric_limits<double>::quiet_NaN();

/// The numeric rows of the inline data block `$name` of `script` (header and blank rows
/// skipped, the text column of a label block dropped); empty if it has none.
std::vector<std::vector<double>> block(const std::string& script, const std::string& name) {
  const std::size_t at = script.find("$" + name + " << EOD\n");
  if (at == std::string::npos) return {};
  std::istringstream rows(script.substr(at));
  std::string row;
  std::getline(rows, row);  // $name << EOD
  std::getline(rows, row);  // the header
  std::vector<std::vector<double>> out;
  while (std::getline(rows, row) && row != "EOD") {
    if (row.empty()) continue;
    std::vector<double> values;
    std::istringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');) {
      try {
        values.push_back(std::stod(cell));
      } catch (const std::invalid_argument&) {
      }
    }
    out.push_back(values);
  }
  return out;
}

/// A port turn from (100, 200) m on an original heading of 30°, the figure's track spanning a
/// 1.2 km box.
TurningCircleFigure port_turn(const TurningCircleIndices& indices) {
  TurningCircleFigure figure{"track", "test", "manoeuvre.csv", {10.0, 100.0, 200.0, 30.0 * degree, -1.0}, indices, {}, 1};
  figure.extent.add(-500.0, -500.0);
  figure.extent.add(700.0, 700.0);
  return figure;
}

/// Along and across the original heading (to the turning side) from the execute position of a
/// figure point (east, north) [m]: the definitions of turning_circle_indices.
std::array<double, 2> along_across(const TrialOrigin& o, double east, double north) {
  const double c = std::cos(o.original_heading), s = std::sin(o.original_heading);
  return {(north - o.x) * c + (east - o.y) * s, o.side * ((east - o.y) * c - (north - o.x) * s)};
}

TEST(TurningCircleFigure, ThePositionsAt90And180DegreesAreWhereTheIndicesWereMeasured) {
  TurningCircleIndices m;
  m.advance = 500.0;
  m.transfer = 400.0;
  m.tactical_diameter = 1000.0;
  m.advance_at_180 = 200.0;
  const TurningCircleFigure figure = port_turn(m);
  const std::string script = gnuplot_turning_circle_script(figure, "out");
  const auto at90 = block(script, "at90"), at180 = block(script, "at180"), execute = block(script, "execute");
  ASSERT_EQ(at90.size(), 1u);
  ASSERT_EQ(at180.size(), 1u);
  ASSERT_EQ(execute.size(), 1u);
  const auto p90 = along_across(figure.origin, at90[0][0], at90[0][1]);
  EXPECT_NEAR(p90[0], 500.0, 1e-9);
  EXPECT_NEAR(p90[1], 400.0, 1e-9);
  const auto p180 = along_across(figure.origin, at180[0][0], at180[0][1]);
  EXPECT_NEAR(p180[0], 200.0, 1e-9);
  EXPECT_NEAR(p180[1], 1000.0, 1e-9);
  // East on the horizontal axis, north up.
  EXPECT_DOUBLE_EQ(execute[0][0], 200.0);
  EXPECT_DOUBLE_EQ(execute[0][1], 100.0);
  EXPECT_NE(script.find("set size ratio -1"), std::string::npos);
  EXPECT_NE(script.find("set xlabel 'y, east [m]'"), std::string::npos);
}

TEST(TurningCircleFigure, TheDimensionArrowsAreAsLongAsTheIndices) {
  TurningCircleIndices m;
  m.advance = 500.0;
  m.transfer = 400.0;
  m.tactical_diameter = 1000.0;
  m.advance_at_180 = 200.0;
  const TurningCircleFigure figure = port_turn(m);
  const std::string script = gnuplot_turning_circle_script(figure, "out");
  const auto arrows = block(script, "dimensions");
  ASSERT_EQ(arrows.size(), 3u);  // advance, transfer, tactical diameter
  const double c = std::cos(figure.origin.original_heading), s = std::sin(figure.origin.original_heading);
  const auto along = [&](const std::vector<double>& a) { return a[3] * c + a[2] * s; };  // (dx east, dy north)
  const auto length = [](const std::vector<double>& a) { return std::hypot(a[2], a[3]); };
  EXPECT_NEAR(along(arrows[0]), 500.0, 1e-9);  // the advance runs along the original heading
  EXPECT_NEAR(length(arrows[0]), 500.0, 1e-9);
  EXPECT_NEAR(length(arrows[1]), 400.0, 1e-9);  // the transfer and the tactical diameter across it
  EXPECT_NEAR(along(arrows[1]), 0.0, 1e-9);
  EXPECT_NEAR(length(arrows[2]), 1000.0, 1e-9);
  EXPECT_NEAR(along(arrows[2]), 0.0, 1e-9);
  // The advance is drawn beside the course on the side away from the turn.
  EXPECT_LT(along_across(figure.origin, arrows[0][0], arrows[0][1])[1], 0.0);
  for (const char* text : {"advance 500.0 m", "transfer 400.0 m", "tactical diameter 1000.0 m"})
    EXPECT_NE(script.find(text), std::string::npos) << text;
}

TEST(TurningCircleFigure, AMeasureNotReachedIsNotDrawn) {
  TurningCircleIndices m;
  m.advance = m.transfer = m.tactical_diameter = m.advance_at_180 = missing;
  const std::string script = gnuplot_turning_circle_script(port_turn(m), "out");
  EXPECT_TRUE(block(script, "at90").empty());
  EXPECT_TRUE(block(script, "at180").empty());
  EXPECT_TRUE(block(script, "dimensions").empty());
  EXPECT_EQ(script.find("$labels"), std::string::npos);
  EXPECT_EQ(block(script, "execute").size(), 1u);
  EXPECT_NE(script.find("title 'track'"), std::string::npos);
}

TEST(ZigzagFigure, TheOvershootsAreMarkedAtTheirPeaks) {
  ZigzagIndices z{};
  z.first_overshoot = 4.9 * degree;
  z.first_overshoot_time = 38.5;
  z.second_overshoot = 4.5 * degree;
  z.second_overshoot_time = 127.0;
  // Port first: the first peak lies at -(10 + 4.9)°, the second at +(10 + 4.5)°.
  const ZigzagFigure figure{"zigzag", "test", "manoeuvre.csv", {10.0, 0.0, 0.0, 0.0, -1.0}, 10.0 * degree, z, 600.0, 1};
  const std::string script = gnuplot_zigzag_script(figure, "out");
  const auto peaks = block(script, "peaks");
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0][0], 48.5, 1e-12);
  EXPECT_NEAR(peaks[0][1], -14.9, 1e-12);
  EXPECT_NEAR(peaks[1][0], 137.0, 1e-12);
  EXPECT_NEAR(peaks[1][1], 14.5, 1e-12);
  EXPECT_NE(script.find("'1st overshoot 4.90°'"), std::string::npos);
  EXPECT_NE(script.find("'2nd overshoot 4.50°'"), std::string::npos);
  // The arrows start on the reversal lines -10° and +10°.
  EXPECT_NE(script.find("set arrow 1 from first 48.5, first -10 to first 48.5, first -14.9"), std::string::npos);
  EXPECT_NE(script.find("set arrow 2 from first 137, first 10 to first 137, first 14.5"), std::string::npos);
}

TEST(ZigzagFigure, AnOvershootNotReachedIsNotMarked) {
  ZigzagIndices z{};
  z.first_overshoot = 4.9 * degree;
  z.first_overshoot_time = 38.5;
  z.second_overshoot = z.second_overshoot_time = missing;
  const ZigzagFigure figure{"zigzag", "test", "manoeuvre.csv", {10.0, 0.0, 0.0, 0.0, 1.0}, 10.0 * degree, z, 60.0, 1};
  const std::string script = gnuplot_zigzag_script(figure, "out");
  EXPECT_EQ(block(script, "peaks").size(), 1u);
  EXPECT_EQ(script.find("2nd overshoot"), std::string::npos);
}

TEST(ManoeuvreCsv, StepZeroEveryNthAndTheLast) {
  std::vector<ManoeuvreSample> samples;
  for (int k = 0; k <= 5; ++k)
    samples.push_back({0.5 * k, 1.0 * k, -1.0 * k, 0.1 * k, 0.01, 5.0, 0.1 * k, 0.2, 0.25});
  EXPECT_EQ(manoeuvre_csv(samples, 2),
            "t_s,x_m,y_m,psi_rad,r_rad_s,speed_m_s,course_rad,rudder_command_rad,rudder_angle_rad\n"
            "0,0,-0,0,0.01,5,0,0.2,0.25\n"
            "1,2,-2,0.2,0.01,5,0.2,0.2,0.25\n"
            "2,4,-4,0.4,0.01,5,0.4,0.2,0.25\n"
            "2.5,5,-5,0.5,0.01,5,0.5,0.2,0.25\n");
}

}  // namespace test_manoeuvre_figures
}  // namespace trackline::io
