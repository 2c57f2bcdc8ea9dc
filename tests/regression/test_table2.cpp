// Regression of the paper's Table 2 (ITAE of w_e, 3 controllers x 3 cases) with the default
// (reproduction) parameters, against golden values that make_golden.cpp wrote to
// golden_itae.csv, against the paper, and against itself at a finer step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_table2 {

using trackline::ControllerType;
namespace paper = trackline::paper;

using Cell = std::pair<std::string, int>;  // (controller spelling, case)

std::map<Cell, double> read_golden() {
  const std::string path = std::string(TRACKLINE_SOURCE_DIR) + "/tests/regression/golden_itae.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::map<Cell, double> golden;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "controller,case,itae_we") << "unexpected header in " << path;
      header = true;
      continue;
    }
    std::stringstream row(line);
    std::string controller, paper_case, value;
    std::getline(row, controller, ',');
    std::getline(row, paper_case, ',');
    std::getline(row, value, ',');
    golden[{controller, std::stoi(paper_case)}] = std::stod(value);
  }
  return golden;
}

double itae(ControllerType c, int paper_case, double step = 0.01) {
  trackline::Scenario sc = paper::case_scenario(paper_case, c);
  sc.simulation.step = step;
  const trackline::RunResult r = trackline::simulate(sc);
  EXPECT_NE(r.status, trackline::RunStatus::non_finite) << trackline::display_name(c) << " case " << paper_case;
  return r.metrics.itae_we;
}

TEST(Table2Golden, FileHoldsAllNineCells) {
  const auto golden = read_golden();
  EXPECT_EQ(golden.size(), 9u);
  for (ControllerType c : paper::table2_controllers)
    for (int k = 1; k <= paper::case_count; ++k) EXPECT_EQ(golden.count({std::string(trackline::to_string(c)), k}), 1u);
}

struct CellParam {
  ControllerType controller;
  int paper_case;
};
// Readable parameter values in test logs (found by ADL on CellParam).
[[maybe_unused]] void PrintTo(const CellParam& p, std::ostream* os) {
  *os << trackline::display_name(p.controller) << " case " << p.paper_case;
}

class Table2Cell : public ::testing::TestWithParam<CellParam> {};

// Golden to 1e-9 relative: the build is deterministic (-ffp-contract=off, fixed RK4 order),
// so any drift is a change in the numerics that should be deliberate. And within 5 % of the
// paper's printed Table 2: the reproduction claim.
TEST_P(Table2Cell, MatchesGoldenAndPaper) {
  const auto [controller, paper_case] = GetParam();
  const double value = itae(controller, paper_case);
  const auto golden = read_golden();
  const auto it = golden.find({std::string(trackline::to_string(controller)), paper_case});
  ASSERT_NE(it, golden.end());
  const double printed = paper::table2_itae(controller, paper_case);
  std::printf("%-8s case %d: ITAE %.10g (golden %.10g, paper %g, %+.2f %%)\n",
              std::string(trackline::display_name(controller)).c_str(), paper_case, value, it->second, printed,
              100.0 * (value - printed) / printed);
  EXPECT_NEAR(value, it->second, 1e-9 * it->second);
  EXPECT_NEAR(value, printed, 0.05 * printed);
}

INSTANTIATE_TEST_SUITE_P(AllCells, Table2Cell,
                         ::testing::Values(CellParam{ControllerType::tlc, 1}, CellParam{ControllerType::tlc, 2},
                                           CellParam{ControllerType::tlc, 3}, CellParam{ControllerType::ndo_tlc, 1},
                                           CellParam{ControllerType::ndo_tlc, 2}, CellParam{ControllerType::ndo_tlc, 3},
                                           CellParam{ControllerType::fdo_tlc, 1}, CellParam{ControllerType::fdo_tlc, 2},
                                           CellParam{ControllerType::fdo_tlc, 3}),
                         [](const auto& cell) {
                           std::string name(trackline::to_string(cell.param.controller));
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name + "_case" + std::to_string(cell.param.paper_case);
                         });

// The paper's ranking under disturbance: FDO-TLC < NDO-TLC < TLC in cases 2 and 3.
TEST(Table2Shape, RankingUnderDisturbance) {
  for (int k : {2, 3}) {
    const double tlc = itae(ControllerType::tlc, k);
    const double ndo = itae(ControllerType::ndo_tlc, k);
    const double fdo = itae(ControllerType::fdo_tlc, k);
    EXPECT_LT(fdo, ndo) << "case " << k;
    EXPECT_LT(ndo, tlc) << "case " << k;
  }
}

// Case 1: the three controllers agree to 1e-9 (the error e stays 0 without a disturbance, so
// no observer acts), and the value is the SOLD's own ITAE, 3 w_e(0) T_s^2 with
// w_e(0) = atan(1.5). The 1e-6 relative bound on the latter is the integrator's, not the
// model's: once |w_e| falls below RK4's O(h^2) stage perturbation (after ~40 s), the kink of
// |w_e| in the integrand defeats RK4's error cancellation; measured 7.4e-8 at h = 0.01 s,
// falling as h^2.
TEST(Table2Shape, CaseOneEqualAcrossControllersAndAnalytic) {
  const double tlc = itae(ControllerType::tlc, 1);
  const double ndo = itae(ControllerType::ndo_tlc, 1);
  const double fdo = itae(ControllerType::fdo_tlc, 1);
  EXPECT_NEAR(ndo, tlc, 1e-9 * tlc);
  EXPECT_NEAR(fdo, tlc, 1e-9 * tlc);
  const double analytic = 3.0 * std::atan(1.5) * 2.3885 * 2.3885;
  std::printf("case 1: ITAE %.12f, 3 atan(1.5) T_s^2 = %.12f, relative %.2e\n", tlc, analytic, (tlc - analytic) / analytic);
  EXPECT_NEAR(tlc, analytic, 1e-6 * analytic);
}

// Step refinement: 0.01 s -> 0.001 s changes the ITAE by < 0.1 % (the requirement), and in
// fact by < 1e-6 (measured 5e-11 for TLC case 2, 4e-9 for FDO-TLC case 3), so the Table 2
// numbers are the ODE's, not the integrator's.
TEST(Table2Convergence, StepRefinementChangesLittle) {
  for (const auto& [c, k] : {std::pair{ControllerType::fdo_tlc, 3}, std::pair{ControllerType::tlc, 2}}) {
    const double coarse = itae(c, k, 0.01);
    const double fine = itae(c, k, 0.001);
    const double rel = std::abs(coarse - fine) / fine;
    std::printf("%s case %d: ITAE %.12g at 0.01 s, %.12g at 0.001 s, relative change %.2e\n",
                std::string(trackline::display_name(c)).c_str(), k, coarse, fine, rel);
    EXPECT_LT(rel, 1e-3);
    EXPECT_LT(rel, 1e-6);
  }
}

// docs/reproduction.md section 3, to the digits it prints: case 1 ends 1.2 mm off the line
// with a 12.3 deg peak rudder for every controller; case 3 peaks at 18.8 deg (TLC) to 19.5 deg
// (NDO-TLC). And no run comes near a 35 deg rudder stop, so the paper's silence on saturation
// (reading: none) does not matter for Table 2.
TEST(Table2Shape, PeakRudderAndFinalCrossTrack) {
  constexpr double deg = 180.0 / 3.141592653589793;
  for (ControllerType c : paper::table2_controllers) {
    SCOPED_TRACE(trackline::display_name(c));
    const trackline::RunResult one = trackline::simulate(paper::case_scenario(1, c));
    EXPECT_NEAR(one.metrics.final_abs_y, 1.2e-3, 0.05e-3);
    EXPECT_NEAR(one.metrics.max_abs_rudder * deg, 12.3, 0.05);
    for (int k = 2; k <= 3; ++k) {
      const trackline::RunResult r = trackline::simulate(paper::case_scenario(k, c));
      EXPECT_LT(r.metrics.max_abs_rudder * deg, 35.0) << "case " << k;
      if (k == 3) {
        EXPECT_GE(r.metrics.max_abs_rudder * deg, 18.75) << "case 3";
        EXPECT_LE(r.metrics.max_abs_rudder * deg, 19.55) << "case 3";
      }
    }
  }
}

}  // namespace test_table2
