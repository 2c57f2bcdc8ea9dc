#include "trackline/metrics/metrics.hpp"

namespace trackline {

void MetricsParams::validate(const char* where) const { check_fields(*this, where); }

}  // namespace trackline
