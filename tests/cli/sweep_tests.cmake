# End-to-end tests of `trackline sweep` and `trackline merge` (docs/sweep.md), through
# cli/support/expect.cmake like the other CLI tests. The runs are short (12 cases of 20 s at
# most), so the whole file takes about a second.
#
# Tests that produce a result directory set up the fixture cli_sweep_runs; the tests that
# compare or merge those directories require it.

set(F ${TRACKLINE_CLI_FIXTURES})
set(W ${TRACKLINE_CLI_WORK})
set(TRACKLINE_SWEEP_METRICS
    "status,itae_we,iae_y,itae_y,final_abs_y,final_abs_we,tail_max_abs_y,max_abs_rudder,total_rudder_variation,switches,settled_max_abs_y,route_end_time,rms_y,settling_time_y,rms_rudder,rms_rudder_rate,rudder_at_limit_share,max_abs_rudder_command,total_rudder_command_variation,tail_rudder_reversals_per_minute,tail_rudder_amplitude,tail_rudder_at_limit_share,tail_rudder_period,max_corner_overshoot,steps,reason")
set(TRACKLINE_SWEEP_MC_HEADER
    "case,controller,vessel.K,vessel.T,disturbance.sine[1].amplitude,${TRACKLINE_SWEEP_METRICS}")
set(TRACKLINE_SWEEP_SUMMARY_KEYS spec_hash cases statistics controllers)
set(runs FIXTURES_SETUP cli_sweep_runs)
set(needs_runs FIXTURES_REQUIRED cli_sweep_runs)

# ---- the reference run, and the same result for any --jobs --------------------------------
# Case 0's K is the first value of case_seed(7, 0)'s stream (tests/io/test_random.cpp has the
# independent reference): the draws are the same on every platform.
trackline_cli_test(sweep_jobs1 CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 1 --out out --no-figures ${runs}
  STDOUT_HAS "12 cases x 3 controllers (Monte Carlo, seed 7)" "FDO-TLC" "ITAE w_e" "wrote out/"
  EXISTS out/cases.csv out/rows.json out/summary.json out/shard.json out/itae.gp ABSENT out/itae.png "out/.*"
  CSV out/cases.csv CSV_HEADER "${TRACKLINE_SWEEP_MC_HEADER}" CSV_ROWS 36
  CSV_CELLS "1,case=0" "1,controller=tlc" "1,vessel.K=0.6309966497680212" "1,vessel.T=0.3050790822665064"
            "2,controller=ndo-tlc" "3,controller=fdo-tlc" "36,case=11" "1,reason="
  JSON out/summary.json JSON_KEYS ${TRACKLINE_SWEEP_SUMMARY_KEYS} JSON_EQ cases=12)
trackline_cli_test(sweep_jobs2 CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 2 --out out --no-figures ${needs_runs}
  SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json
       out/shard.json=${W}/sweep_jobs1/out/shard.json out/rows.json=${W}/sweep_jobs1/out/rows.json
  JSON out/shard.json JSON_EQ format=trackline-sweep-shard/1 cases=12 shard=0 shards=1 rows=36)
trackline_cli_test(sweep_jobs_default CODE 0 ARGS sweep ${F}/sweep_mc.yaml --out out --no-figures ${needs_runs}
  SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json)
# The same bytes one case at a time and in SIMD lanes of each width (sim/batch.hpp); the
# reference run above used the default, the machine's widest.
foreach(lanes off 2 4 8)
  trackline_cli_test(sweep_lanes_${lanes} CODE 0 ARGS sweep ${F}/sweep_mc.yaml --jobs 1 --lanes ${lanes} --out out --no-figures
    ${needs_runs}
    SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json
         out/shard.json=${W}/sweep_jobs1/out/shard.json out/rows.json=${W}/sweep_jobs1/out/rows.json)
endforeach()
trackline_cli_test(sweep_bad_lanes CODE 64 ARGS sweep ${F}/sweep_mc.yaml --lanes 3 --out out STDERR_HAS "--lanes" ABSENT out)

# ---- shards, merged back into the unsharded result byte for byte ---------------------------
foreach(n 2 3)
  math(EXPR last "${n} - 1")
  foreach(k RANGE ${last})
    trackline_cli_test(sweep_shard_${k}of${n} CODE 0
      ARGS sweep ${F}/sweep_mc.yaml --shard ${k}/${n} --jobs 2 --out out --no-figures ${runs}
      STDOUT_HAS "shard ${k}/${n}" JSON out/shard.json JSON_EQ shard=${k} shards=${n} cases=12)
  endforeach()
endforeach()
trackline_cli_test(sweep_shard_rows CODE 0 ARGS sweep ${F}/sweep_mc.yaml --shard 1/3 --out out --no-figures
  CSV out/cases.csv CSV_HEADER "${TRACKLINE_SWEEP_MC_HEADER}" CSV_ROWS 12
  CSV_CELLS "1,case=1" "4,case=4" "12,case=10")
trackline_cli_test(sweep_merge2 CODE 0
  ARGS merge ${W}/sweep_shard_1of2/out ${W}/sweep_shard_0of2/out --out out --no-figures ${needs_runs}
  STDOUT_HAS "merged 2 directories: 12 cases x 3 controllers"
  SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json
       out/shard.json=${W}/sweep_jobs1/out/shard.json out/rows.json=${W}/sweep_jobs1/out/rows.json)
trackline_cli_test(sweep_merge3 CODE 0
  ARGS merge ${W}/sweep_shard_2of3/out ${W}/sweep_shard_0of3/out ${W}/sweep_shard_1of3/out --out out --no-figures
  ${needs_runs}
  SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json
       out/shard.json=${W}/sweep_jobs1/out/shard.json)
# A whole result is shard 0/1: merging it alone gives it back.
trackline_cli_test(sweep_merge_whole CODE 0 ARGS merge ${W}/sweep_jobs1/out --out out --no-figures ${needs_runs}
  SAME out/cases.csv=${W}/sweep_jobs1/out/cases.csv out/summary.json=${W}/sweep_jobs1/out/summary.json)

# ---- merges that must be refused: exit 65, nothing written ---------------------------------
trackline_cli_test(sweep_merge_incomplete CODE 65
  ARGS merge ${W}/sweep_shard_0of3/out ${W}/sweep_shard_1of3/out --out out ${needs_runs}
  STDERR_HAS "merge: shard 2/3 is missing" ABSENT out)
trackline_cli_test(sweep_merge_duplicate CODE 65
  ARGS merge ${W}/sweep_shard_0of3/out ${W}/sweep_shard_1of3/out ${W}/sweep_shard_0of3/out ${W}/sweep_shard_2of3/out
  --out out ${needs_runs}
  STDERR_HAS "are both shard 0/3" ABSENT out)
trackline_cli_test(sweep_other_1of2 CODE 0 ARGS sweep ${F}/sweep_other.yaml --shard 1/2 --out out --no-figures ${runs})
trackline_cli_test(sweep_merge_other_sweep CODE 65
  ARGS merge ${W}/sweep_shard_0of2/out ${W}/sweep_other_1of2/out --out out ${needs_runs}
  STDERR_HAS "sweep_other_1of2/out belongs to another sweep: spec_hash" ABSENT out)
trackline_cli_test(sweep_merge_mixed_counts CODE 65
  ARGS merge ${W}/sweep_shard_0of2/out ${W}/sweep_shard_1of3/out --out out ${needs_runs}
  STDERR_HAS "the shard counts differ" ABSENT out)
trackline_cli_test(sweep_merge_missing_dir CODE 66 ARGS merge ${W}/sweep_no_such_dir --out out
  STDERR_HAS "cannot read shard.json" "sweep_no_such_dir/shard.json" ABSENT out)
trackline_cli_test(sweep_merge_no_dirs CODE 64 ARGS merge --out out STDERR_HAS "DIR" "required")

# ---- the grid order, and failures that do not stop the others ------------------------------
# Last key fastest: case 1 is the first with disturbance.constant 1e300, case 2 the first
# with sold_start command, case 4 the first with K 0.7.
trackline_cli_test(sweep_grid CODE 1 NO_INVARIANT_CHECKS ARGS sweep ${F}/sweep_grid.yaml --out out --no-figures
  STDOUT_HAS "8 cases x 1 controllers (grid)"
  STDERR_HAS "4 of 8 runs failed (status non_finite or invalid); their reasons are in out/cases.csv"
  EXISTS out/cases.csv out/summary.json out/shard.json out/itae.gp
  CSV out/cases.csv
  CSV_HEADER "case,controller,vessel.K,controller.sold_start,disturbance.constant,${TRACKLINE_SWEEP_METRICS}"
  CSV_ROWS 8
  CSV_CELLS "1,case=0" "1,vessel.K=0.5" "1,controller.sold_start=output" "1,disturbance.constant=0"
            "1,status=not_converged" "1,steps=100"
            "2,case=1" "2,disturbance.constant=1e+300" "2,status=non_finite"
            "2,reason=the state became non-finite at step 1 (t = 0.01 s)"
            "3,controller.sold_start=command" "3,disturbance.constant=0" "5,vessel.K=0.7"
            "5,controller.sold_start=output" "8,case=7" "8,vessel.K=0.7" "8,controller.sold_start=command"
            "8,status=non_finite")
# T drawn from [-0.3, 0.5]: cases 0 and 2 are negative, refused by the scenario rules.
trackline_cli_test(sweep_invalid CODE 1 ARGS sweep ${F}/sweep_invalid.yaml --out out --no-figures
  STDERR_HAS "4 of 16 runs failed"
  EXISTS out/cases.csv out/summary.json out/shard.json ABSENT "out/.*"
  CSV out/cases.csv CSV_HEADER "case,controller,vessel.T,${TRACKLINE_SWEEP_METRICS}" CSV_ROWS 16
  CSV_CELLS "1,vessel.T=-0.20849043116942817" "1,status=invalid" "1,itae_we=" "1,steps="
            "1,reason=vessel.T: -0.20849043116942817 must be finite and > 0 and <= 10000 s (T < 0 is a course-unstable vessel and not supported: its yaw mode grows as exp(-t/T) whenever the rudder saturates)"
            "3,status=not_converged" "3,steps=500" "3,reason=" "5,status=invalid" "6,status=invalid"
  JSON out/summary.json JSON_EQ cases=8)

# ---- bad specs and command lines ------------------------------------------------------------
trackline_cli_test(sweep_unknown_key CODE 65 ARGS sweep ${F}/sweep_bad_unknown_key.yaml --out out
  STDERR_HAS "sweep_bad_unknown_key.yaml:3:1: controlers: unknown key (did you mean 'controllers'?)" ABSENT out)
trackline_cli_test(sweep_unknown_key_path CODE 65 ARGS sweep ${F}/sweep_bad_key_path.yaml --out out
  STDERR_HAS "sweep_bad_key_path.yaml:7:5: monte_carlo.draws.vessel.Kx: unknown key (did you mean 'K'?)"
  ABSENT out)
trackline_cli_test(sweep_wrong_type CODE 65 ARGS sweep ${F}/sweep_bad_type.yaml --out out
  STDERR_HAS "sweep_bad_type.yaml:5:10: monte_carlo.cases: expected a whole number from 1 to 500000, got 'twelve'"
  ABSENT out)
trackline_cli_test(sweep_missing_base CODE 66 ARGS sweep ${F}/sweep_missing_base.yaml --out out
  STDERR_HAS "cannot read scenario" "no_such_base.yaml" "No such file or directory" ABSENT out)
trackline_cli_test(sweep_missing_spec CODE 66 ARGS sweep ${F}/sweep_no_such_spec.yaml --out out
  STDERR_HAS "cannot read sweep spec" ABSENT out)
trackline_cli_test(sweep_spec_is_scenario CODE 65 ARGS sweep ${F}/sweep_base.yaml --out out
  STDERR_HAS "sweep_base.yaml:" "name: unknown key" ABSENT out)
trackline_cli_test(sweep_shard_out_of_range CODE 64 ARGS sweep ${F}/sweep_mc.yaml --shard 3/3 --out out
  STDERR_HAS "--shard" "'3/3' is not K/N" "K is 0-based" ABSENT out)
trackline_cli_test(sweep_shard_syntax CODE 64 ARGS sweep ${F}/sweep_mc.yaml --shard 1-2 --out out
  STDERR_HAS "--shard" "'1-2' is not K/N" ABSENT out)
trackline_cli_test(sweep_bad_jobs CODE 64 ARGS sweep ${F}/sweep_mc.yaml --jobs 0 --out out STDERR_HAS "--jobs" ABSENT out)
trackline_cli_test(sweep_output_is_file CODE 73 ARGS sweep ${F}/sweep_mc.yaml --out out PREPARE file:out
  STDERR_HAS "cannot create output directory out" ABSENT "*.tmp.*")

# ---- the figure --------------------------------------------------------------------------------
trackline_cli_test(sweep_without_gnuplot CODE 0 ARGS sweep ${F}/sweep_mc.yaml --out out PATH_ENV /nonexistent
  STDERR_HAS "gnuplot not found: figure not rendered; install gnuplot-nox and run: gnuplot out/itae.gp"
  EXISTS out/itae.gp ABSENT out/itae.png out/itae.svg "out/.*")
find_program(TRACKLINE_GNUPLOT gnuplot)
if(TRACKLINE_GNUPLOT)
  trackline_cli_test(sweep_figure CODE 0 ARGS sweep ${F}/sweep_mc.yaml --shard 0/2 --out out LOOSE_STDERR
    EXISTS out/itae.gp out/itae.png out/itae.svg ABSENT "out/.*")
endif()

# ---- help ------------------------------------------------------------------------------------
trackline_cli_test(help_lists_sweep CODE 0 ARGS --help STDOUT_HAS "sweep" "merge")
foreach(command sweep merge)
  trackline_cli_test(help_${command} CODE 0 ARGS ${command} --help STDOUT_HAS "Usage" "trackline ${command}" "Exit codes")
endforeach()

# ---- a route: the path keys sweep like any other, the route metrics in every row -----------
trackline_cli_test(sweep_route CODE 0 ARGS sweep ${F}/sweep_route.yaml --out out --no-figures
  STDOUT_HAS "2 cases x 2 controllers (grid)" "FDO-TLC" "ILOS-PID"
  CSV out/cases.csv CSV_HEADER "case,controller,path.turn_radius,${TRACKLINE_SWEEP_METRICS}" CSV_ROWS 4
  CSV_CELLS "1,controller=fdo-tlc" "2,controller=ilos-pid" "1,path.turn_radius=20" "4,path.turn_radius=40"
            "1,switches=2" "2,switches=2" "3,switches=2" "4,switches=2" "1,route_end_time=nan" "4,route_end_time=nan")
