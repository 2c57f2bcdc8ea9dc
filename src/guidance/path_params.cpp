#include "trackline/guidance/path_params.hpp"

namespace trackline {

void PathParams::validate(const char* where) const {
  // Every path's ranges, so that a value out of range is refused whatever the type; the
  // rules that need a complete path (at least two points, fillets that fit) only for `type`.
  check_fields(*this, where);
  std::apply([&](const auto&... each) { (check_fields(each, where), ...); }, parameters);
  visit_type([&]<class P>(std::type_identity<P>) { of<P>().validate(where); });
  geo.validate(where);
}

AnyPath make_path(const PathParams& path) { return make_path(Validated<PathParams>(path, "path")); }

AnyPath make_path(const Validated<PathParams>& path) {
  // PathParams::validate checked the Params of `type` whole (the others' ranges only).
  return path->visit_type([&]<class P>(std::type_identity<P>) {
    return AnyPath(std::in_place_type<P>, part_of(path, path->of<P>()));
  });
}

}  // namespace trackline
