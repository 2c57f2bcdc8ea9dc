// The controller registry's cold path: validating every controller section, making the
// controller a scenario names, and its step bound.
#include "control_parts.hpp"
#include "trackline/control/controller.hpp"

namespace trackline {

using control_parts::field;

void ControllerParams::validate(const char* where) const {
  validate_sections(where);
  validate_across_sections(where);
}

void ControllerParams::validate_sections(const char* where) const {
  check_fields(*this, where);  // type: one of the registry's (the sections below validate themselves)
  validate_params(connection, where);
  // Every section, not only those `type` uses: a scenario stays valid when only the type changes.
  validate_params(tlc, where);
  validate_params(ndo, field(where, "ndo").c_str());
  validate_params(fdo, field(where, "fdo").c_str());
  validate_params(los, field(where, "los").c_str());
  validate_params(reference, field(where, "reference").c_str());
  validate_params(pid, field(where, "pid").c_str());
  validate_params(speed, field(where, "speed").c_str());
}

void ControllerParams::validate_across_sections(const char* where) const {
  // Each section is checked by validate_sections, once; of a controller's assembled Params
  // only the rules across sections are left (its validate() would check every section again).
  for_each_controller([&]<class C>(std::type_identity<C>) {
    const typename C::Params assembled = params_for<C>(*this);
    if constexpr (requires { assembled.validate_across_sections(where); })
      assembled.validate_across_sections(where);
  });
}

Controller make_controller(const ControllerParams& params) { return make_controller(Validated<ControllerParams>(params)); }

Controller make_controller(const Validated<ControllerParams>& checked) {
  const ControllerParams& params = *checked;
  return visit_controller_type(params.type, [&]<class C>(std::type_identity<C>) -> Controller {
    // ControllerParams::validate covers every controller's assembled Params: made unchecked.
    if constexpr (std::is_constructible_v<C, const Validated<typename C::Params>&>)
      return C(part_of(checked, params_for<C>(params)));
    else
      return make_controller_of<C>(params);
  });
}

StepBound controller_step_bound(const ControllerParams& params) noexcept {
  return visit_controller_type(params.type, [&]<class C>(std::type_identity<C>) {
    return C::step_bound(params_for<C>(params));
  });
}

}  // namespace trackline
