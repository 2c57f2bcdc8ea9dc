#include "trackline/metrics/metrics.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

void MetricsParams::validate(const char* where) const { require_positive(k, std::string(where) + ".k"); }

}  // namespace trackline
