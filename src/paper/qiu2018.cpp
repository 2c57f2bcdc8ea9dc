#include "trackline/paper/qiu2018.hpp"

#include <string>

#include "trackline/core/error.hpp"

namespace trackline::paper {

Scenario case_scenario(int paper_case, ControllerType controller, ParameterSet set) {
  if (paper_case < 1 || paper_case > case_count) throw_parameter_error("paper case", paper_case, "must be 1, 2 or 3");
  Scenario s;  // defaults are the paper's vessel, initial state and the reproduction readings
  s.name = "paper-case" + std::to_string(paper_case) + "-" + std::string(to_string(controller));
  s.controller.type = controller;
  if (paper_case >= 2) s.disturbance.sine.push_back({0.2, 0.1, 0.0});  // eq. 65
  if (paper_case == 3) s.disturbance.sine.push_back({0.3, 0.3, 0.0});  // eq. 66
  if (set == ParameterSet::printed) {
    if (controller == ControllerType::ndo_tlc) s.controller.tlc.omega_n = 2.0;
    s.controller.fdo.epsilon = 4.0;
    // The printed values with the other gains at the defaults, as the paper prints them: none
    // derived from the printed omega_n (docs/tuning.md).
    s.controller.gains = GainSource::given;
  }
  return s;
}

double table2_itae(ControllerType controller, int paper_case) {
  static constexpr double table[3][3] = {
      {16.82, 1934.0, 3251.0},   // TLC (rows in table2_controllers order)
      {16.82, 197.9, 845.0},     // NDO-TLC
      {16.82, 31.47, 86.02},     // FDO-TLC
  };
  if (paper_case < 1 || paper_case > case_count) throw_parameter_error("paper case", paper_case, "must be 1, 2 or 3");
  for (std::size_t column = 0; column < table2_controllers.size(); ++column)
    if (table2_controllers[column] == controller) return table[column][paper_case - 1];
  throw_parameter_error("controller", static_cast<double>(controller.index()), "is not one of the paper's Table 2");
}

}  // namespace trackline::paper
