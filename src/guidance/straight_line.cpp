#include "trackline/guidance/straight_line.hpp"

#include <cmath>

#include "trackline/core/math.hpp"

namespace trackline {

void StraightLinePath::validate(const char* where) const { check_fields(*this, where); }

FarthestCoordinate StraightLine::farthest_coordinate(const StraightLinePath& path) {
  FarthestCoordinate farthest;
  farthest.consider("x0", path.x0);
  farthest.consider("y0", path.y0);
  return farthest;
}

PathSketch StraightLine::sketch(const StraightLinePath& line, const TrackReach& tracks) {
  const auto [s, c] = math::sincos(line.course);
  double lo = 0.0, hi = 100.0;
  if (const auto span = projected_span({line.x0, line.y0}, c, s, tracks.plane)) {
    const double margin = span_margin(*span);
    lo = (*span)[0] - margin;
    hi = (*span)[1] + margin;
  }
  PathSketch sketch;
  sketch.title = "track line";
  sketch.lines.push_back({{line.x0 + lo * c, line.y0 + lo * s}, {line.x0 + hi * c, line.y0 + hi * s}});
  return sketch;
}

}  // namespace trackline
