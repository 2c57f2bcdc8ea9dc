#include "trackline/guidance/spline_path.hpp"

#include <algorithm>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

using Point = std::array<double, 2>;

std::string point_name(const std::string& where, std::size_t i) {
  return where + ".spline_points[" + std::to_string(i) + "]";
}

std::string point_text(const Point& p) { return "(" + format_number(p[0]) + ", " + format_number(p[1]) + ")"; }

/// Newton steps of the closest-point search: quadratic convergence from the best sample
/// reaches round-off in 3-4; the rest only cost when a step is clamped.
constexpr int newton_steps = 8;
/// Samples of the closest-point search on [0, 1] (s = 0, 1/4, ..., 1).
constexpr int search_samples = 5;

/// 5-point Gauss-Legendre on [-1, 1]: nodes and weights (exact for degree 9).
constexpr std::array<double, 5> gauss_nodes{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                            0.9061798459386640};
constexpr std::array<double, 5> gauss_weights{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                              0.4786286704993665, 0.2369268850561891};

/// The unit tangent of `segment` at s: p'/|p'|, or where the parametrisation stops (p' = 0:
/// a corner where makima gives both coordinates a zero slope, as at every corner of MSS's
/// demo route) the limit of p'/|p'| from inside the interval: the direction of p'' (times
/// -1 at s = 1, approached from below), else of p''' = 6 c3.
Point unit_tangent(const SplineInterval& segment, double s) noexcept {
  Point d = segment.first(s);
  if (d[0] == 0.0 && d[1] == 0.0) {
    d = segment.second(s);
    const double sign = s == 1.0 ? -1.0 : 1.0;
    d = {sign * d[0], sign * d[1]};
    if (d[0] == 0.0 && d[1] == 0.0) d = segment.c3;
  }
  const double speed = math::hypot(d[0], d[1]);
  return {d[0] / speed, d[1] / speed};
}

/// kappa = (x' y'' - y' x'') / (x'^2 + y'^2)^(3/2) [1/m]; 0 where p' = 0 (such a corner has
/// no finite curvature; on MSS's demo route the polyline's lines have none either).
double curvature_of(const SplineInterval& segment, double s) noexcept {
  const Point d = segment.first(s);
  const Point dd = segment.second(s);
  const double speed2 = d[0] * d[0] + d[1] * d[1];
  if (speed2 == 0.0) return 0.0;
  return (d[0] * dd[1] - d[1] * dd[0]) / (speed2 * std::sqrt(speed2));
}

}  // namespace

void makima_slopes(const std::vector<double>& values, std::vector<double>& slopes) {
  const std::size_t n = values.size();
  slopes.assign(n, 0.0);
  if (n < 2) return;
  if (n == 2) {
    slopes[0] = slopes[1] = values[1] - values[0];
    return;
  }
  // delta_j for j = -2 ... n: stored at index j + 2.
  std::vector<double> delta(n + 3);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i + 2] = values[i + 1] - values[i];
  delta[1] = 2.0 * delta[2] - delta[3];
  delta[0] = 2.0 * delta[1] - delta[2];
  delta[n + 1] = 2.0 * delta[n] - delta[n - 1];
  delta[n + 2] = 2.0 * delta[n + 1] - delta[n];
  // weight(j) = |delta_{j+1} - delta_j| + |delta_{j+1} + delta_j| / 2, for j = -2 ... n - 1.
  const auto weight = [&delta](std::size_t index) {
    return std::abs(delta[index + 1] - delta[index]) + 0.5 * std::abs(delta[index + 1] + delta[index]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double w1 = weight(i + 2);  // j = i
    const double w2 = weight(i);      // j = i - 2
    const double sum = w1 + w2;
    slopes[i] = sum == 0.0 ? 0.0 : (w1 / sum) * delta[i + 1] + (w2 / sum) * delta[i + 2];
  }
}

double SplineInterval::arc_length(double s) const noexcept {
  // Two halves of [0, s]: the speed |p'| is the root of a quartic, not a polynomial.
  double total = 0.0;
  const double half = 0.5 * s;
  for (int part = 0; part < 2; ++part) {
    const double mid = half * (part + 0.5);
    for (std::size_t k = 0; k < gauss_nodes.size(); ++k) {
      const Point d = first(mid + 0.5 * half * gauss_nodes[k]);
      total += gauss_weights[k] * math::hypot(d[0], d[1]);
    }
  }
  return 0.5 * half * total;
}

void SplinePathParams::validate(const char* where) const {
  const std::string base(where);
  const std::size_t n = spline_points.size();
  if (n < 2)
    throw ParameterError(base + ".spline_points", base + ".spline_points has " + std::to_string(n) + " point" +
                                                      (n == 1 ? "" : "s") + ": a spline needs at least 2");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(spline_points[i][0]) || !std::isfinite(spline_points[i][1])) {
      const std::string name = point_name(base, i);
      throw ParameterError(name, name + " = " + point_text(spline_points[i]) + " must be finite");
    }
    if (i > 0 && spline_points[i] == spline_points[i - 1]) {
      const std::string name = point_name(base, i);
      throw ParameterError(name, name + " = " + point_text(spline_points[i]) + " repeats " + point_name(base, i - 1) +
                                     ": the spline's tangent would be undefined there");
    }
  }
  check_fields(*this, where);
}

SplinePath::SplinePath(const Validated<SplinePathParams>& path) : path_(*path) {
  const std::vector<Point>& p = path_.spline_points;
  const std::size_t n = p.size();
  std::array<std::vector<double>, 2> values;
  std::array<std::vector<double>, 2> slopes;
  for (std::size_t c = 0; c < 2; ++c) {
    values[c].resize(n);
    for (std::size_t i = 0; i < n; ++i) values[c][i] = p[i][c];
    makima_slopes(values[c], slopes[c]);
  }
  intervals_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    SplineInterval& segment = intervals_[i];
    for (std::size_t c = 0; c < 2; ++c) {
      // The cubic Hermite interpolant on unit spacing: value and slope at both ends.
      const double delta = values[c][i + 1] - values[c][i];
      const double d0 = slopes[c][i];
      const double d1 = slopes[c][i + 1];
      segment.c0[c] = values[c][i];
      segment.c1[c] = d0;
      segment.c2[c] = 3.0 * delta - 2.0 * d0 - d1;
      segment.c3[c] = d0 - 2.0 * delta + d1;
    }
    segment.length = segment.arc_length(1.0);
  }
}

double SplinePath::closest_parameter(std::size_t i, const Pose& pose) const noexcept {
  const SplineInterval& segment = intervals_[i];
  const auto distance2 = [&](double s) {
    const Point q = segment.point(s);
    const double dx = q[0] - pose.x;
    const double dy = q[1] - pose.y;
    return dx * dx + dy * dy;
  };
  double s = 0.0;
  double best = distance2(0.0);
  for (int k = 1; k < search_samples; ++k) {
    const double candidate = static_cast<double>(k) / (search_samples - 1);
    const double d2 = distance2(candidate);
    if (d2 < best) {
      best = d2;
      s = candidate;
    }
  }
  for (int k = 0; k < newton_steps; ++k) {
    const Point q = segment.point(s);
    const Point d = segment.first(s);
    const Point dd = segment.second(s);
    const double ex = q[0] - pose.x;
    const double ey = q[1] - pose.y;
    const double g = ex * d[0] + ey * d[1];
    const double slope = d[0] * d[0] + d[1] * d[1] + ex * dd[0] + ey * dd[1];
    // Not convex here (beyond the centre of curvature): keep the best sample or last step.
    if (!(slope > 0.0)) break;
    const double next = std::clamp(s - g / slope, 0.0, 1.0);
    if (next == s) break;
    s = next;
  }
  return s;
}

PathFrame SplinePath::frame_of(std::size_t i, const Pose& pose) const noexcept {
  const SplineInterval& segment = intervals_[i];
  const double s = closest_parameter(i, pose);
  const Point q = segment.point(s);
  const Point t = unit_tangent(segment, s);
  const double dx = pose.x - q[0];
  const double dy = pose.y - q[1];
  const double beyond = dx * t[0] + dy * t[1];
  const bool past_end = i + 1 == intervals_.size() && s == 1.0 && beyond > 0.0;
  const double kappa = past_end ? 0.0 : curvature_of(segment, s);
  return PathFrame{-dx * t[1] + dy * t[0], segment.arc_length(s) + beyond, math::atan2(t[1], t[0]), kappa, t[0], t[1]};
}

double SplinePath::switching_function(const Pose& pose) const noexcept {
  if (active_ + 1 >= intervals_.size()) return -1.0;
  const double s = closest_parameter(active_, pose);
  if (s < 1.0) return s - 1.0;
  return past_normal(intervals_[active_], pose);
}

double SplinePath::end_function(const Pose& pose) const noexcept { return past_normal(intervals_.back(), pose); }

double SplinePath::past_normal(const SplineInterval& segment, const Pose& pose) noexcept {
  const Point q = segment.point(1.0);
  const Point t = unit_tangent(segment, 1.0);
  return (pose.x - q[0]) * t[0] + (pose.y - q[1]) * t[1];
}

std::size_t SplinePath::interval_at(double w, double& s) const noexcept {
  const double last = static_cast<double>(intervals_.size() - 1);
  const double index = std::clamp(std::floor(w), 0.0, last);
  s = w - index;
  return static_cast<std::size_t>(index);
}

std::array<double, 2> SplinePath::point(double w) const noexcept {
  double s = 0.0;
  const std::size_t i = interval_at(w, s);
  return intervals_[i].point(s);
}

double SplinePath::tangent(double w) const noexcept {
  double s = 0.0;
  const std::size_t i = interval_at(w, s);
  const Point d = unit_tangent(intervals_[i], s);
  return math::atan2(d[1], d[0]);
}

double SplinePath::curvature(double w) const noexcept {
  double s = 0.0;
  const std::size_t i = interval_at(w, s);
  return curvature_of(intervals_[i], s);
}

FarthestCoordinate SplinePath::farthest_coordinate(const SplinePathParams& path) {
  FarthestCoordinate farthest;
  for (std::size_t i = 0; i < path.spline_points.size(); ++i)
    for (const double c : path.spline_points[i]) farthest.consider("spline_points[" + std::to_string(i) + "]", c);
  return farthest;
}

PathSketch SplinePath::sketch(const SplinePathParams& params, const TrackReach&) {
  const SplinePath path(params);
  PathSketch sketch;
  Polyline line{path.interval(0).point(0.0)};
  for (std::size_t i = 0; i < path.segment_count(); ++i)
    for (std::size_t k = 1; k <= sketch_samples; ++k)
      line.push_back(path.interval(i).point(static_cast<double>(k) / static_cast<double>(sketch_samples)));
  sketch.lines.push_back(std::move(line));
  sketch.waypoints = params.spline_points;
  sketch.title = "spline (makima) through " + std::to_string(params.spline_points.size()) + " waypoints";
  return sketch;
}

std::size_t SplinePath::sketch_points(const SplinePathParams& path) noexcept {
  const std::size_t n = path.spline_points.size();
  return n + 1 + sketch_samples * (n > 0 ? n - 1 : 0);
}

}  // namespace trackline
