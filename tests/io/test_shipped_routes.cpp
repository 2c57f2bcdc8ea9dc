// The shipped routes (scenarios/route-*.yaml) with every registered controller: step
// independence of every metric (issue 9 requirement 8: 0.01 s against 0.001 s within 0.1 %),
// which needs the located switches (sim/runner.hpp) and the interpolated route end (M39).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

namespace fs = std::filesystem;

TEST(ShippedRoutes, EveryMetricIsStepIndependent) {
  int routes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("route-", 0) != 0 || entry.path().extension() != ".yaml") continue;
    ++routes;
    for (trackline::ControllerType type : trackline::all_controller_types) {
      trackline::Scenario coarse = trackline::io::load_scenario(entry.path()).scenario;
      coarse.controller.type = type;
      trackline::Scenario fine = coarse;
      coarse.simulation.step = 0.01;
      fine.simulation.step = 0.001;
      const trackline::RunResult a = trackline::simulate(coarse);
      const trackline::RunResult b = trackline::simulate(fine);
      SCOPED_TRACE(name + ", " + std::string(trackline::to_string(type)));
      EXPECT_EQ(a.status, b.status);
      for (const trackline::MetricField& field : trackline::metric_fields) {
        const double x = field.get(a.metrics), y = field.get(b.metrics);
        if (std::isnan(y)) {
          EXPECT_TRUE(std::isnan(x)) << field.key;
          continue;
        }
        // 0.1 % of the fine step's value, no absolute floor: an index that is 0 at one step
        // (switches on a circle) must be 0 at the other.
        EXPECT_NEAR(x, y, 1e-3 * std::abs(y)) << field.key;
      }
    }
  }
  EXPECT_EQ(routes, 4) << "the shipped routes: lawn-mower with and without fillets, harbour, circle";
}

}  // namespace
