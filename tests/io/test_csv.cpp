// The trajectory CSV writes its numbers into a caller's buffer (it runs inside the
// simulation loop, where nothing may allocate); its text must be trackline::format_number's,
// the one number formatter of every other file.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/study/random.hpp"

namespace trackline::io {
namespace test_csv {

/// The trajectory row of a sample whose eighteen numbers are `v` (the column order of csv.hpp,
/// less the segment) on route segment 7.
std::string row_of(const std::array<double, 18>& v) {
  Sample s{};
  s.time = v[0];
  s.vessel = {v[1], v[2], v[3], v[4]};
  s.measurement.cross_track = v[5];
  s.rudder = v[6];
  s.control.rudder = v[7];
  s.control.output_we = v[8];
  s.control.nominal_we = v[9];
  s.eta = v[10];
  s.control.disturbance_estimate = v[11];
  s.frame.along_track = v[12];
  s.frame.tangent = v[13];
  s.frame.curvature = v[14];
  s.segment = 7;
  s.course = v[15];
  s.speed = v[16];
  s.rudder_angle = v[17];
  TrajectoryRowBuffer buffer;
  return std::string(format_trajectory_row(s, buffer));
}

TEST(TrajectoryCsv, NumbersAreFormatNumbersText) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values{0.0,
                             -0.0,
                             0.1,
                             1e-5,
                             -2.2250738585072014e-308,  // the longest shortest form
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             inf,
                             -inf,
                             std::numeric_limits<double>::quiet_NaN(),
                             300.0,
                             -1e-300,
                             2.5,
                             1.0 / 3.0};
  Random random(20180601);
  for (int i = 0; i < 1200; ++i) values.push_back(std::bit_cast<double>(random.next()));  // any bits: NaNs too
  for (std::size_t first = 0; first + 18 <= values.size(); first += 18) {
    std::array<double, 18> v{};
    std::string expected;
    for (std::size_t k = 0; k < 18; ++k) {
      v[k] = values[first + k];
      expected += (k > 0 ? "," : "") + (k == 15 ? std::string("7,") : std::string()) + format_number(v[k]);
    }
    EXPECT_EQ(row_of(v), expected + "\n");
  }
}

}  // namespace test_csv
}  // namespace trackline::io
