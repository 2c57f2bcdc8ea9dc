# `trackline design SCENARIO`: every gain with its value and reason (docs/tuning.md, docs/cli.md).
set(F ${TRACKLINE_CLI_FIXTURES})
set(TRACKLINE_SLOW_USV --set vessel.K=0.25 --set vessel.T=4 --set vessel.alpha=0 --set vessel.speed=2.5
    --set rudder.max_angle=0.6108652381980153)

# The paper's vessel without rudder limits: the paper's gains, each from its rule.
trackline_cli_test(design_paper CODE 0 ARGS design ${F}/short.yaml
  STDOUT_HAS "controller.gains  derived" "omega_n                  3 " "D1-D4: min(omega_p min(1, sqrt(b/b_p)) = 3, angle cap none"
             "fdo.beta                 1000 " "fdo.theta_bound          10 " "k                        0.005 ")
# The issue's USV: omega_n capped by the rudder's authority, |eta_hat| by what the rudder gives.
trackline_cli_test(design_slow_usv CODE 0 ARGS design ${F}/short.yaml ${TRACKLINE_SLOW_USV} --all
  STDOUT_HAS "omega_n                  0.436916" "the rudder's authority |K/T| delta_max = 0.03818 rad/s^2"
             "fdo.theta_bound          0.0381791" "los.lookahead            100 " "pid.integral_time")
# Only the controller's own gains without --all (TLC has no observer gains).
trackline_cli_test(design_one_controller CODE 0 ARGS design ${F}/short.yaml --set controller.type=tlc
  STDOUT_HAS "controller        tlc" "sold_time_constant")
# A key the scenario sets is given; the rules after it use its value.
trackline_cli_test(design_key_set CODE 0 ARGS design ${F}/short.yaml ${TRACKLINE_SLOW_USV} --set controller.k=0.02 --all
  STDOUT_HAS "given (the scenario sets controller.k)" "D13: Delta_p k_p/k = 1/k = 50 m")
trackline_cli_test(design_given CODE 0 ARGS design ${F}/short.yaml ${TRACKLINE_SLOW_USV} --set controller.gains=given
  STDOUT_HAS "controller.gains  given" "omega_n                  3 " "given (controller.gains: given)")
trackline_cli_test(design_bad_spelling CODE 65 ARGS design ${F}/short.yaml --set controller.gains=derive
  STDERR_HAS "controller.gains")
trackline_cli_test(design_missing CODE 66 ARGS design missing.yaml)
