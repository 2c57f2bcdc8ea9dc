#pragma once
/// @file
/// The umbrella header of the core library (the CMake target trackline::trackline, pkg-config
/// `trackline`): every public header of core/, plant/, guidance/, control/, sim/, metrics/
/// and paper/, and the version. The io libraries (scenario files, outputs, sweeps:
/// trackline::io, pkg-config `trackline-io`) have their own headers under scenario/, output/
/// and study/. tests/unit/test_umbrella.cpp checks that nothing is left out.

#include "trackline/version.hpp"

// core: angles, errors, field tables, signals, RK4
#include "trackline/core/angle.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/fields_markdown.hpp"
#include "trackline/core/finite.hpp"
#include "trackline/core/invariant.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/math_functions.hpp"
#include "trackline/core/output_redefinition.hpp"
#include "trackline/core/part_section.hpp"
#include "trackline/core/pose.hpp"
#include "trackline/core/quantity.hpp"
#include "trackline/core/random.hpp"
#include "trackline/core/registry.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/status.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/surge.hpp"
#include "trackline/core/test_parts_hook.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/core/yaw_input.hpp"

// plant: the vessels, the rudder and the sea
#include "trackline/plant/container.hpp"
#include "trackline/plant/disturbance.hpp"
#include "trackline/plant/environment.hpp"
#include "trackline/plant/mariner.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/otter.hpp"
#include "trackline/plant/rudder.hpp"
#include "trackline/plant/rudder_servo.hpp"
#include "trackline/plant/sea.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/plant/vessel_type.hpp"

// guidance: paths and their frames
#include "trackline/guidance/arc_frame.hpp"
#include "trackline/guidance/circle_path.hpp"
#include "trackline/guidance/geo_reference.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/path_params.hpp"
#include "trackline/guidance/path_sketch.hpp"
#include "trackline/guidance/spline_path.hpp"
#include "trackline/guidance/straight_line.hpp"
#include "trackline/guidance/waypoint_route.hpp"

// control: the registered controllers and their pieces
#include "trackline/control/connection.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/control/design.hpp"
#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/fuzzy.hpp"
#include "trackline/control/gain_source.hpp"
#include "trackline/control/los.hpp"
#include "trackline/control/los_pid.hpp"
#include "trackline/control/lyapunov.hpp"
#include "trackline/control/ndo_tlc.hpp"
#include "trackline/control/sampled.hpp"
#include "trackline/control/sold.hpp"
#include "trackline/control/speed.hpp"
#include "trackline/control/tlc.hpp"

// sim: the closed loop, the runner, scenarios and manoeuvres
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/batch.hpp"
#include "trackline/sim/closed_loop.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/gain_design.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/sim/simulate_with.hpp"
#include "trackline/sim/stop.hpp"

// metrics and the paper's cases
#include "trackline/metrics/metrics.hpp"
#include "trackline/paper/qiu2018.hpp"
