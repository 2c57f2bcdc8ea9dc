#include "trackline/core/vessel_params.hpp"

#include <cmath>
#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void NomotoParams::validate(const char* where) const {
  // The ranges, with the reasons for T < 0 and alpha < 0 (the table in vessel_params.hpp).
  // T < 0 is a course-unstable vessel. With an exact design model and an unbounded rudder the
  // TLC inversion cancels it, but with rudder limits (35 deg, 10 deg/s) the measured runs
  // never come back to the line (model.md section 5.2), and the observers' and the step
  // bound's analysis assume a stable yaw mode: refused, with the reason.
  check_fields(*this, where);
  const std::string prefix = std::string(where) + '.';
  if (!std::isfinite(1.0 / T)) throw_parameter_error(prefix + "T", T, "must be large enough that 1/T is finite");
  // The controllers divide by b = K/T and by 1/b: both must be finite.
  const double b = K / T;
  if (!(std::isfinite(b) && std::isfinite(1.0 / b)))
    throw_parameter_error(prefix + "K", K,
                          "gives a rudder effectiveness K/T = " + format_number(b) + " 1/s^2 (with T = " +
                              format_number(T) + " s) whose value or inverse is not finite");
  // Inside the ranges but meaningless (issue 12): T = 1e300 "converged" with a 5.7e299 rad
  // rudder, since the controllers command the rudder through 1/b; alpha = 1e10 failed at once.
  if (!(T <= max_yaw_time_constant))
    throw_parameter_error(prefix + "T", T,
                          "must be <= 1e4 s: beyond any vessel's yaw time constant (large tankers: 10^2-10^3 s); the "
                          "controllers' rudder grows as T/K");
  if (!(alpha <= max_norrbin_coefficient))
    throw_parameter_error(prefix + "alpha", alpha,
                          "must be <= 1e4 s^2: the cubic term's local yaw pole (1 + 3 alpha r^2)/T then outruns RK4 at "
                          "the usual steps (alpha = 1e10 became non-finite at t = 4.4 s with h = 0.01 s)");
  if (!(speed >= min_vessel_speed))
    throw_parameter_error(prefix + "speed", speed,
                          "must be >= 1e-3 m/s (1 mm/s, below any vessel's steerage way): the path kinematics scale "
                          "with the speed, so a slower vessel does not move and a run from the line reads as converged");
  if (!(std::abs(b) >= min_rudder_effectiveness && std::abs(b) <= max_rudder_effectiveness))
    throw_parameter_error(prefix + "K", K,
                          "gives a rudder effectiveness |K/T| = " + format_number(std::abs(b)) + " 1/s^2 (with T = " +
                              format_number(T) +
                              " s) outside [1e-6, 1e6]: the controllers command the rudder through T/K, so the rudder "
                              "(or its response) is then meaningless");
}

}  // namespace trackline
