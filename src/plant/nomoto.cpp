#include "trackline/plant/nomoto.hpp"

namespace trackline {

Nomoto::Nomoto(const NomotoParams& params)
    : params_((params.validate("vessel"), params)),
      inverse_T_(1.0 / params.T),
      rudder_effectiveness_(params.rudder_effectiveness()) {}

}  // namespace trackline
