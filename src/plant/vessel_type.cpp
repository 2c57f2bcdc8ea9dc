#include "trackline/plant/vessel_type.hpp"

#include <string>

namespace trackline {

void VesselParams::validate(const char* where) const {
  check_fields(*this, where);
  Vessels::for_each([&]<class V>(std::type_identity<V>) {
    const std::string key = FieldDoc(V::section).key.empty() ? std::string(where)
                                                             : std::string(where) + "." + std::string(FieldDoc(V::section).key);
    of<V>().validate(key.c_str());
  });
}

StepBound VesselParams::step_bound() const noexcept {
  return visit_type([&]<class V>(std::type_identity<V>) { return V::step_bound(of<V>()); });
}

double VesselParams::start_speed() const {
  return visit_type([&]<class V>(std::type_identity<V>) { return V::start_speed(of<V>()); });
}

std::optional<NomotoParams> VesselParams::design_model() const noexcept {
  return visit_type([&]<class V>(std::type_identity<V>) -> std::optional<NomotoParams> {
    if constexpr (VesselWithDesignModel<V>)
      return V::design_model(of<V>());
    else
      return std::nullopt;
  });
}

std::string_view VesselParams::design_model_origin() const noexcept {
  return visit_type([&]<class V>(std::type_identity<V>) -> std::string_view {
    if constexpr (requires { { V::design_model_origin } -> std::convertible_to<std::string_view>; })
      return V::design_model_origin;
    else
      return "the design model equals the vessel";
  });
}

const YawInput& VesselParams::yaw_input() const noexcept {
  return visit_type([&]<class V>(std::type_identity<V>) -> const YawInput& { return V::steered_by; });
}

AnyVessel make_vessel(const VesselParams& vessel) { return make_vessel(Validated<VesselParams>(vessel, "vessel")); }

AnyVessel make_vessel(const Validated<VesselParams>& vessel) {
  // VesselParams::validate checked every model's Params, so the chosen one's too.
  return vessel->visit_type(
      [&]<class V>(std::type_identity<V>) { return AnyVessel(std::in_place_type<V>, make_vessel_of<V>(vessel)); });
}

}  // namespace trackline
