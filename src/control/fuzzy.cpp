// Validation and construction of the fuzzy basis of FDO-TLC (M17).
#include "trackline/control/fuzzy.hpp"

#include <cmath>

#include "control_parts.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

using control_parts::field;

void FuzzyParams::validate(const char* where) const {
  check_fields(*this, where);
  if (!std::isfinite(1.0 / membership_width))
    throw_parameter_error(field(where, "membership_width"), membership_width, "must be large enough that 1/width is finite");
  // The basis' recurrence divides neighbouring grades (M17); beyond d = spacing/width = 16,
  // exp(-2 d^2) approaches underflow and 0/0 turns the basis NaN between centres.
  if (!(membership_spacing <= max_spacing_ratio * membership_width))
    throw_parameter_error(field(where, "membership_spacing"), membership_spacing,
                          "must be <= " + format_number(max_spacing_ratio) +
                              " membership_width = " + format_number(max_spacing_ratio * membership_width) +
                              " (wider gaps make the normalised basis NaN between the centres)");
}

FuzzyBasis::FuzzyBasis(const Validated<FuzzyParams>& params) {
  inv_width_ = 1.0 / params->membership_width;
  spacing_ = params->membership_spacing;
  step_ = params->membership_spacing / params->membership_width;
  decay_ = math::exp(-2.0 * step_ * step_);
}

}  // namespace trackline
