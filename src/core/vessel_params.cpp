#include "trackline/core/vessel_params.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void NomotoParams::validate(const char* where) const {
  const std::string prefix = std::string(where) + '.';
  require_nonzero(K, prefix + "K");
  require_positive(T, prefix + "T");
  require_nonnegative(alpha, prefix + "alpha");
  require_positive(speed, prefix + "speed");
}

}  // namespace trackline
