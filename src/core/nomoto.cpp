#include "trackline/plant/nomoto.hpp"

namespace trackline {

Nomoto::Nomoto(const NomotoParams& params) : params_(params) { params_.validate("vessel"); }

}  // namespace trackline
