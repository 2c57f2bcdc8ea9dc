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
  // The cross-field rule of K and T (issue 12): T = 1e300 "converged" with a 5.7e299 rad
  // rudder, since the controllers command the rudder through 1/b. T's, alpha's and the
  // speed's own bounds are their table's ranges.
  if (!(std::abs(b) >= min_rudder_effectiveness && std::abs(b) <= max_rudder_effectiveness))
    throw_parameter_error(prefix + "K", K,
                          "gives a rudder effectiveness |K/T| = " + format_number(std::abs(b)) + " 1/s^2 (with T = " +
                              format_number(T) +
                              " s) outside [" + format_number(min_rudder_effectiveness) + ", " +
                              format_number(max_rudder_effectiveness) + "] 1/s^2: the controllers command the rudder through T/K, so the rudder "
                              "(or its response) is then meaningless");
}

}  // namespace trackline
