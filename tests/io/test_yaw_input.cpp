// One command for every vessel (issue 23 requirement 3): the yaw input each registered vessel
// declares (core/yaw_input.hpp, V::steered_by) names the outputs. A rudder-steered vessel's
// CSV, MAT, summary and figures keep the rudder's names byte for byte; the Otter's carry its
// yaw moment tau_N [N m]. The rudder section is refused for the Otter (its limit is the
// allocation's), and the manoeuvre trials run in its yaw moment.
#include <gtest/gtest.h>

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_directory.hpp"
#include "trackline/core/error.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/mat.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/output/report.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/study/recorded_run.hpp"

namespace test_yaw_input {

namespace fs = std::filesystem;
using namespace trackline;

/// SIMotter's ALOS scenario, shortened to `duration` [s].
Scenario otter_scenario(double duration = 20.0) {
  Scenario s = io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / "otter-simotter-alos.yaml").scenario;
  s.simulation.duration = duration;
  return s;
}

/// The paper's case 2 for 20 s, the Nomoto vessel.
Scenario ship_scenario() {
  Scenario s = io::load_scenario(fs::path(TRACKLINE_SOURCE_DIR) / "scenarios" / "paper-case2.yaml").scenario;
  s.simulation.duration = 20.0;
  return s;
}

std::string header_of(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

TEST(YawInputOutputs, EveryRegisteredVesselDeclaresItsOwn) {
  for (const VesselType type : all_vessel_types) {
    VesselParams vessel;
    vessel.type = type;
    const YawInput& input = vessel.yaw_input();
    if (to_string(type) == "otter") {
      EXPECT_EQ(input, yaw_moment_input);
      EXPECT_FALSE(input.is_angle);
      EXPECT_EQ(input.unit, "N m");
    } else {
      EXPECT_EQ(input, rudder_angle_input) << to_string(type);
      EXPECT_TRUE(input.is_angle);
    }
  }
  EXPECT_EQ(registered_yaw_inputs().size(), Vessels::size);
}

TEST(YawInputOutputs, TheRudderKeepsTodaysNamesAndTheYawMomentHasItsOwn) {
  // The rudder's names are the columns' own (the default argument is the rudder).
  EXPECT_EQ(io::trajectory_columns(rudder_angle_input), io::trajectory_columns());
  EXPECT_EQ(io::trajectory_header(rudder_angle_input),
            "t_s,x_m,y_m,psi_rad,r_rad_s,cross_track_m,rudder_rad,rudder_command_rad,we_rad,we_nominal_rad,"
            "eta_rad_s2,eta_hat_rad_s2,along_track_m,path_tangent_rad,curvature_1_m,segment,course_rad,speed_m_s,"
            "rudder_angle_rad\n");
  EXPECT_EQ(io::trajectory_header(yaw_moment_input),
            "t_s,x_m,y_m,psi_rad,r_rad_s,cross_track_m,yaw_moment_n_m,yaw_moment_command_n_m,we_rad,we_nominal_rad,"
            "eta_rad_s2,eta_hat_rad_s2,along_track_m,path_tangent_rad,curvature_1_m,segment,course_rad,speed_m_s,"
            "yaw_moment_actual_n_m\n");
  const std::vector<std::string> manoeuvre = io::manoeuvre_columns(yaw_moment_input);
  EXPECT_EQ(manoeuvre[7], "yaw_moment_command_n_m");
  EXPECT_EQ(manoeuvre[8], "yaw_moment_actual_n_m");
  EXPECT_EQ(io::manoeuvre_columns(rudder_angle_input), io::manoeuvre_columns());
  // The metrics: the ship's keys unchanged, the Otter's named for its input.
  for (const MetricField& field : metric_fields) {
    const MetricName ship = metric_name(field, rudder_angle_input);
    EXPECT_EQ(ship.key, field.key);
    EXPECT_EQ(ship.unit, field.unit);
    EXPECT_EQ(ship.label, field.label);
    EXPECT_EQ(ship.doc, field.doc);
  }
  EXPECT_EQ(metric_name(metric_fields[6], yaw_moment_input).key, "max_abs_yaw_moment");
  EXPECT_EQ(metric_name(metric_fields[6], yaw_moment_input).unit, "N m");
  EXPECT_EQ(metric_name(metric_fields[7], yaw_moment_input).key, "total_yaw_moment_variation");
  EXPECT_EQ(metric_name(metric_fields[7], yaw_moment_input).doc, "sum |tau_N_{n+1} - tau_N_n| (M24)");
}

TEST(YawInputOutputs, AnOtterRunsOutputsNameTheYawMoment) {
  const Scenario scenario = otter_scenario();
  const YawInput& input = scenario.vessel.yaw_input();
  const io::RecordedRun run = io::simulate_recorded(Validated<Scenario>(scenario));
  const std::string csv = io::trajectory_csv(run.samples, input);
  EXPECT_EQ(header_of(csv) + "\n", io::trajectory_header(yaw_moment_input));
  const io::Json summary = io::summary_json(scenario, run.result);
  EXPECT_TRUE(summary.contains("max_abs_yaw_moment"));
  EXPECT_TRUE(summary.contains("total_yaw_moment_variation"));
  EXPECT_FALSE(summary.contains("max_abs_rudder"));
  EXPECT_FALSE(summary.contains("total_rudder_variation"));
  EXPECT_EQ(summary["max_abs_yaw_moment"].get<double>(), run.result.metrics.max_abs_rudder);
  const std::string text = io::summary_text(scenario, run.result);
  EXPECT_NE(text.find("max |yaw moment|"), std::string::npos) << text;
  EXPECT_NE(text.find(" N m"), std::string::npos) << text;
  EXPECT_EQ(text.find("max |yaw moment|  0"), std::string::npos) << text;
  EXPECT_NE(text.find("N m\n"), std::string::npos) << "a yaw moment has no degrees:\n" << text;
  EXPECT_EQ(text.find("rudder"), std::string::npos) << text;

  // The streamed CSV is the same text.
  std::ostringstream streamed;
  io::TrajectoryCsvWriter writer(streamed, input);
  for (const Sample& s : run.samples) writer(s);
  EXPECT_EQ(streamed.str(), csv);
}

TEST(YawInputOutputs, AShipRunsOutputsKeepTheRudder) {
  const Scenario scenario = ship_scenario();
  const io::RecordedRun run = io::simulate_recorded(Validated<Scenario>(scenario));
  EXPECT_EQ(io::trajectory_csv(run.samples, scenario.vessel.yaw_input()), io::trajectory_csv(run.samples));
  const io::Json summary = io::summary_json(scenario, run.result);
  EXPECT_TRUE(summary.contains("max_abs_rudder"));
  EXPECT_TRUE(summary.contains("total_rudder_variation"));
  EXPECT_FALSE(summary.contains("max_abs_yaw_moment"));
  const std::string text = io::summary_text(scenario, run.result);
  EXPECT_NE(text.find("max |rudder|"), std::string::npos) << text;
  // Angles for people in degrees (docs/cli.md): the rudder's largest angle and RMS in deg, its
  // rate in deg/s; ITAE w_e in the paper's rad s^2.
  const auto line = [&](const std::string& label) {
    const std::size_t at = text.find(label);
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_TRUE(line("max |rudder| ").ends_with(" deg")) << text;
  EXPECT_TRUE(line("RMS rudder rate").ends_with(" deg/s")) << text;
  EXPECT_TRUE(line("ITAE w_e").ends_with(" rad s^2")) << text;
  EXPECT_EQ(text.find(" rad\n"), std::string::npos) << text;
  const double max_deg = std::stod(line("max |rudder| ").substr(std::string("max |rudder| ").size()));
  EXPECT_NEAR(max_deg, run.result.metrics.max_abs_rudder * 180.0 / std::numbers::pi, 1e-3 * std::max(1.0, max_deg));
}

struct MatCloser {
  void operator()(mat_t* m) const noexcept { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const noexcept { Mat_VarFree(v); }
};

/// The field names of the struct variable `name` in the MAT file `file`.
std::vector<std::string> struct_fields(const fs::path& file, const char* name) {
  const std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) return {};
  const std::unique_ptr<matvar_t, VarFreer> var(Mat_VarRead(mat.get(), name));
  if (!var || var->class_type != MAT_C_STRUCT) return {};
  std::vector<std::string> out;
  char* const* names = Mat_VarGetStructFieldnames(var.get());
  for (unsigned i = 0; i < Mat_VarGetNumberOfFields(var.get()); ++i) out.emplace_back(names[i]);
  return out;
}

TEST(YawInputOutputs, AnOtterRunsMatFileNamesTheYawMoment) {
  const Scenario scenario = otter_scenario(5.0);
  const io::RecordedRun run = io::simulate_recorded(Validated<Scenario>(scenario));
  test::ScratchDirectory dir("yaw-input-mat");
  const fs::path file = dir.path / "trajectory.mat";
  io::OutputBatch batch;
  io::add_mat_file(batch, file,
                   {{"trajectory", io::trajectory_mat(run.samples, scenario.vessel.yaw_input())},
                    {"summary", io::mat_from_json(io::summary_json(scenario, run.result))}});
  batch.commit();
  EXPECT_EQ(struct_fields(file, "trajectory"), io::trajectory_columns(yaw_moment_input));
  const std::vector<std::string> summary = struct_fields(file, "summary");
  EXPECT_NE(std::find(summary.begin(), summary.end(), "max_abs_yaw_moment"), summary.end());
  EXPECT_EQ(std::find(summary.begin(), summary.end(), "max_abs_rudder"), summary.end());
}

TEST(YawInputOutputs, TheSignalsFigureShowsTheYawMomentUnscaled) {
  io::SignalsFigure figure{"signals", "otter", {{"ALOS-PID", "trajectory.csv"}}, 20.0, 1, yaw_moment_input};
  const std::string otter = io::gnuplot_signals_script(figure, ".");
  EXPECT_NE(otter.find("set title 'Yaw moment'"), std::string::npos) << otter;
  EXPECT_NE(otter.find("set ylabel 'τ_N [N m]'"), std::string::npos) << otter;
  // The actual input (column 19, yaw_moment_actual_n_m) is drawn, not scaled.
  EXPECT_NE(otter.find(":($19) with lines"), std::string::npos) << "the moment is not scaled:\n" << otter;
  EXPECT_EQ(otter.find("Rudder"), std::string::npos) << otter;
  EXPECT_EQ(otter.find(":($7) with lines"), std::string::npos) << "no command curve unless asked:\n" << otter;
  // Heading ψ (column 4) with the course over ground χ (column 17) dotted beside it, in degrees;
  // w_e (column 9) in degrees too; the speed over ground U (column 18) only when asked.
  EXPECT_NE(otter.find(":($4*deg) with lines lt 1 title"), std::string::npos) << otter;
  EXPECT_NE(otter.find(":($17*deg) with lines lt 1 dt 3 lw 1 notitle"), std::string::npos) << otter;
  EXPECT_NE(otter.find(":($9*deg) with lines lt 1 title"), std::string::npos) << otter;
  EXPECT_NE(otter.find("set ylabel 'w_e [deg]'"), std::string::npos) << otter;
  EXPECT_EQ(otter.find("Speed over ground"), std::string::npos) << otter;
  figure.speed = true;
  const std::string moving = io::gnuplot_signals_script(figure, ".");
  EXPECT_NE(moving.find("set title 'Speed over ground U'"), std::string::npos) << moving;
  EXPECT_NE(moving.find(":($18) with lines lt 1 title"), std::string::npos) << moving;
  // Each panel's title clear of the panel above: time tic labels only under the last panel.
  const std::size_t labelled = moving.find("set format x '%");
  ASSERT_NE(labelled, std::string::npos) << moving;
  EXPECT_EQ(moving.find("set format x '%", labelled + 1), std::string::npos) << moving;
  EXPECT_GT(labelled, moving.rfind("set title ")) << moving;
  EXPECT_LT(moving.find("set format x ''"), moving.find("set title 'Output-redefinition w_e'")) << moving;
  figure.speed = false;
  figure.input = rudder_angle_input;
  const std::string ship = io::gnuplot_signals_script(figure, ".");
  EXPECT_NE(ship.find("set title 'Rudder angle'"), std::string::npos) << ship;
  EXPECT_NE(ship.find(":($19*deg) with lines"), std::string::npos) << ship;
  // A vessel whose actuator lags: the command applied (column 7, rudder_rad) beside it, dashed.
  figure.command_dashed = true;
  const std::string servo = io::gnuplot_signals_script(figure, ".");
  EXPECT_NE(servo.find(":($19*deg) with lines lt 1 title"), std::string::npos) << servo;
  EXPECT_NE(servo.find(":($7*deg) with lines lt 1 dt 3 lw 1 notitle"), std::string::npos) << servo;
}

TEST(YawInputOutputs, TheOttersRudderLimitsAreRefusedNamingTheKey) {
  for (const char* key : {"max_angle", "max_rate"}) {
    Scenario scenario = otter_scenario();
    (std::string(key) == "max_angle" ? scenario.rudder.max_angle : scenario.rudder.max_rate) = 0.5;
    try {
      scenario.validate();
      ADD_FAILURE() << key << " was accepted";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("rudder.") + key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("N m"), std::string::npos) << e.what();
    }
  }
  // No limit (the default, or .inf written out) is the Otter's own: accepted.
  EXPECT_NO_THROW(otter_scenario().validate());
  // A ship keeps its rudder limits.
  Scenario ship = ship_scenario();
  ship.rudder.max_angle = 0.5;
  ship.rudder.max_rate = 0.2;
  EXPECT_NO_THROW(ship.validate());
}

TEST(YawInputOutputs, TheOttersRudderKeyIsRefusedWithoutADegreesSuggestion) {
  const std::string otter = "vessel: {type: otter}\ncontroller: {type: alos-pid}\nsimulation: {step: 0.05, duration: 10}\n"
                            "rudder: {max_angle: 20}\n";
  try {
    (void)io::parse_scenario(otter, "otter.yaml");
    ADD_FAILURE() << "rudder.max_angle was accepted for the Otter";
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("otter.yaml:4"), std::string::npos) << message;
    EXPECT_NE(message.find("rudder.max_angle"), std::string::npos) << message;
    EXPECT_NE(message.find("yaw moment tau_N [N m]"), std::string::npos) << message;
    EXPECT_EQ(message.find("degrees"), std::string::npos) << message;
  }
  // A ship's rudder bound of 20 is refused with the degrees suggested.
  try {
    (void)io::parse_scenario("rudder: {max_angle: 20}\n", "ship.yaml");
    ADD_FAILURE() << "rudder.max_angle = 20 rad was accepted";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("write `20 deg` for degrees"), std::string::npos) << e.what();
  }
}

TEST(YawInputOutputs, TheOttersTurningCircleAtTwentyNewtonMetres) {
  Scenario scenario = otter_scenario();
  scenario.environment.current.speed = 0.0;
  ManoeuvreParams trial;
  trial.rudder = yaw_moment_input.turning_circle_amplitude;  // 20 N m
  trial.duration = 300.0;
  const ManoeuvreResult result = run_manoeuvre(scenario, trial);
  // docs/vessels.md M53: r = 0.19628 rad/s, radius 6.41 m, U = 1.2583 m/s.
  EXPECT_NEAR(result.turning_circle.steady_yaw_rate, 0.19628, 5e-5);
  EXPECT_NEAR(result.turning_circle.steady_turning_radius, 6.41, 5e-3);
  EXPECT_NEAR(result.turning_circle.steady_speed, 1.2583, 5e-4);
  EXPECT_NEAR(result.samples.back().rudder_angle, 20.0, 1e-9) << "the propellers deliver the 20 N m";
  EXPECT_EQ(header_of(io::manoeuvre_csv(result.samples, 20, yaw_moment_input)),
            "t_s,x_m,y_m,psi_rad,r_rad_s,speed_m_s,course_rad,yaw_moment_command_n_m,yaw_moment_actual_n_m");
  // A yaw moment has no π/2 bound; a rudder angle has.
  trial.rudder = 40.0;
  EXPECT_NO_THROW(trial.validate(0.05, "manoeuvre", yaw_moment_input));
  EXPECT_THROW(trial.validate(0.05, "manoeuvre", rudder_angle_input), ParameterError);
}

TEST(YawInputOutputs, TheOttersZigzagOvershootsAreSane) {
  Scenario scenario = otter_scenario();
  scenario.environment.current.speed = 0.0;
  ManoeuvreParams trial;
  trial.type = ManoeuvreType::zigzag;
  trial.rudder = yaw_moment_input.zigzag_amplitude;
  trial.heading_change = 10.0 * std::numbers::pi / 180.0;
  trial.duration = 60.0;
  const ManoeuvreResult result = run_manoeuvre(scenario, trial);
  const double degree = std::numbers::pi / 180.0;
  // Measured (docs/vessels.md): 2.78° and 3.14°, the first reversal 1.32 s after the execute.
  EXPECT_GT(result.zigzag.first_overshoot, 1.0 * degree);
  EXPECT_LT(result.zigzag.first_overshoot, 5.0 * degree);
  EXPECT_GT(result.zigzag.second_overshoot, 1.0 * degree);
  EXPECT_LT(result.zigzag.second_overshoot, 5.0 * degree);
  EXPECT_GT(result.zigzag.initial_turning_time, 0.5);
  EXPECT_LT(result.zigzag.initial_turning_time, 3.0);
}

}  // namespace test_yaw_input
