#pragma once
/// @file
/// Batch studies: one base scenario run for many cases (a grid of values or Monte Carlo
/// draws over any scenario key) and several controllers, on several threads or in shards on
/// several machines, with results that are bit-identical however they are computed.
/// Format and outputs: docs/sweep.md.
///
/// The pieces, in the order a sweep uses them: the spec
/// (`load_sweep_spec`) and its expansion into cases; shards; running the cases
/// (`run_sweep`) into rows; the rows as cases.csv and their statistics as summary.json;
/// shard.json and `merge_sweep_parts`, which joins shards into the unsharded result; and
/// `write_sweep_outputs`, which writes every file of a result as one batch.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/metrics/metrics.hpp"
#include "trackline/output/cost.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/mat.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/runner.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/study/random.hpp"

namespace trackline::io {

// ---- the spec ----------------------------------------------------------------------------

/// A distribution of one drawn key, with the relative forms already resolved against the
/// base value (docs/sweep.md).
struct Distribution {
  enum class Kind { uniform, normal };
  Kind kind = Kind::uniform;
  double a = 0.0;  ///< uniform: lower bound; normal: mean
  double b = 0.0;  ///< uniform: upper bound; normal: standard deviation
  /// uniform: a + (b - a) u with u = random.uniform(); normal: a + b random.normal().
  [[nodiscard]] double sample(Random& random) const noexcept;
};

/// One value given to a key: a number, or the text of a YAML scalar (a string key such as
/// controller.sold_start).
using SweepValue = ScenarioValue;

/// The value as the right-hand side of a --set override (io::yaml_scalar): numbers in the
/// shortest text that reads back to the same double (.inf, -.inf, .nan in YAML's spelling),
/// texts double-quoted.
[[nodiscard]] std::string override_text(const SweepValue& value);

/// The value as a cases.csv cell: numbers as trackline::format_number, text as it is.
[[nodiscard]] std::string cell_text(const SweepValue& value);

/// One key that the sweep varies.
struct SweepParameter {
  std::string key_path;            ///< as for --set, e.g. "disturbance.sine[0].amplitude"; its cases.csv column
  ScenarioTemplate::Key key;       ///< the key path found in the base scenario
  std::vector<SweepValue> values;  ///< grid: its values, in the spec's order
  Distribution distribution;       ///< Monte Carlo: how it is drawn
};

/// A parsed, checked sweep spec (docs/sweep.md).
struct SweepSpec {
  enum class Design { grid, monte_carlo };

  std::string file;                         ///< the spec's file name, for messages
  std::filesystem::path base_file;          ///< the base scenario, resolved against the spec's directory
  std::string text;                         ///< the spec's own content (for the hash and the manifest)
  std::string base_text;                    ///< its content, read once (for the hash)
  ScenarioTemplate base;                    ///< the base scenario read once, with `set`; each case is a copy of it
  std::vector<std::string> overrides;       ///< `set`: "key.path=value", applied first, in order
  std::vector<ControllerType> controllers;  ///< each case runs once per controller, in this order
  Design design = Design::grid;
  std::vector<SweepParameter> parameters;  ///< the varied keys, in the spec's order
  std::uint64_t seed = 0;                  ///< Monte Carlo: the base seed
  std::size_t monte_carlo_cases = 0;       ///< Monte Carlo: the number of cases
  std::string hash;                        ///< spec_hash: 16 hex digits of FNV-1a 64 over the spec and base texts
  std::vector<std::string> notes;     ///< facts worth telling, e.g. that the design model follows drawn vessel keys
  std::vector<std::string> warnings;  ///< the base scenario parser's warnings
  /// The base scenario's vessel's yaw input: the metric columns' names and units
  /// (max_abs_rudder [rad], or max_abs_yaw_moment [N m] for the Otter). A case whose vessel is
  /// steered by another input is invalid: one column holds one unit.
  YawInput yaw_input = rudder_angle_input;
  /// `metric`: the primary index, an index into metric_fields (default 0, the paper's ITAE of
  /// w_e): summary.json's `primary_metric` and the distribution figure's values. With a current
  /// the crab angle a vessel holds keeps w_e off 0 on the line: report itae_y or iae_y there
  /// (docs/sweep.md, "The primary metric").
  std::size_t metric = 0;

  /// Grid: the product of the value counts (1 for an empty grid); Monte Carlo: `cases`.
  [[nodiscard]] std::size_t case_count() const noexcept;

  /// The value of every parameter in case `index` (0-based). Grid: the case's index read as
  /// a mixed-radix number whose last digit is the last key's value index, i.e. nested loops
  /// in the spec's order with the last key fastest. Monte Carlo: one Random(case_seed(seed,
  /// index)) per case, drawing the keys in the spec's order.
  /// @throws std::out_of_range if index >= case_count().
  [[nodiscard]] std::vector<SweepValue> case_values(std::size_t index) const;

  /// The overrides that make case `index` with `controller` out of the base scenario: `set`,
  /// then "key.path=value" per parameter, then "controller.type=...". `case_scenario` builds
  /// the same scenario without reading text.
  [[nodiscard]] std::vector<std::string> case_overrides(std::size_t index, ControllerType controller) const;

  /// Case `index` with `controller`: a copy of `base` with each parameter's value set and
  /// controller.type, resolved and validated as parse_scenario with case_overrides would.
  /// @throws ScenarioError on a value the scenario rules refuse; std::out_of_range as case_values.
  [[nodiscard]] LoadedScenario case_scenario(std::size_t index, ControllerType controller) const;

  /// The varied key paths, in order.
  [[nodiscard]] std::vector<std::string> key_paths() const;
};

/// Parses sweep spec text. `file` names it in messages; `directory` is where its `base`
/// path is resolved from (the spec file's directory). Strict like scenario files: unknown or
/// duplicate keys, wrong types and invalid values are errors naming file:line:col and the
/// key path. Every key path is checked against the base scenario (unknown keys get the
/// scenario parser's "did you mean" hint); values that the scenario's rules refuse (a
/// negative T) are not spec errors but make their cases fail as `invalid`.
/// `base_text`, if given, is the base scenario's content, used in place of reading the file
/// (a replay from a manifest, which records both texts).
/// @throws ScenarioError on an invalid spec or base scenario; InputError if the base
/// scenario cannot be read.
[[nodiscard]] SweepSpec parse_sweep_spec(std::string_view text, const std::string& file,
                                         const std::filesystem::path& directory,
                                         std::optional<std::string_view> base_text = std::nullopt);

/// Reads and parses a sweep spec file.
/// @throws InputError if it or its base scenario cannot be read; ScenarioError as parse_sweep_spec.
[[nodiscard]] SweepSpec load_sweep_spec(const std::filesystem::path& file);

// ---- shards ------------------------------------------------------------------------------

/// The memory a sweep's rows may take [bytes]. Every row (one run: a case with one
/// controller) is held until the files are written, and cases.csv, rows.json and
/// summary.json are built whole (so that they are byte-identical for any --jobs and after a
/// merge): a sweep, and a merge, of the largest size the limits admit stays within it. 3 GB
/// keeps docs/sweep.md's 10^5-case, three-controller study (3·10^5 rows, 1.8 GB since the
/// 22 indices of issue 24) in reach of one merge job while refusing what no machine holds
/// (the 10^9-case grid that ran out of memory after 15 s). It was 2 GB with 11 indices.
inline constexpr std::size_t sweep_memory_bytes = 3'000'000'000;
/// What one row costs until the files are written [bytes], measured with margin
/// (docs/sweep.md, "Limits": 6.1 kB a run with 4 varied keys since issue 24's indices, peak
/// RSS; 4.0 kB before): a fixed part, and a part per varied key.
inline constexpr std::size_t sweep_row_bytes = 6'000;
inline constexpr std::size_t sweep_value_bytes = 250;

/// The most runs (cases x controllers) a sweep varying `keys` keys may have:
/// sweep_memory_bytes / (sweep_row_bytes + keys x sweep_value_bytes); 500,000 with no key,
/// 428,571 with 4.
[[nodiscard]] constexpr std::size_t max_sweep_runs(std::size_t keys) noexcept {
  const std::size_t cost = keys > (sweep_memory_bytes - sweep_row_bytes) / sweep_value_bytes
                               ? sweep_memory_bytes
                               : sweep_row_bytes + keys * sweep_value_bytes;
  return sweep_memory_bytes / cost;
}

/// The most cases one sweep may have (a grid's product of value counts, monte_carlo.cases):
/// max_sweep_runs(0), one controller and no key.
inline constexpr std::size_t max_sweep_cases = max_sweep_runs(0);

/// The most shards N a sweep may be cut into (--shard K/N, shard.json's `shards`): one case
/// per shard at the largest sweep; a larger N could only give empty shards.
inline constexpr std::size_t max_sweep_shards = max_sweep_cases;

/// Shard K of N (0-based K, 0 <= K < N): the cases whose index i has i mod N = K.
struct Shard {
  std::size_t index = 0;  ///< K
  std::size_t count = 1;  ///< N; 0/1 is the whole sweep
  [[nodiscard]] bool contains(std::size_t case_index) const noexcept { return case_index % count == index; }
  friend bool operator==(const Shard&, const Shard&) = default;
};

/// Parses "K/N" (decimal, 0 <= K < N <= max_sweep_shards); nullopt if `text` is anything else.
[[nodiscard]] std::optional<Shard> parse_shard(std::string_view text) noexcept;

// ---- running -----------------------------------------------------------------------------

/// How a case with one controller ended: a run's RunStatus, or `invalid` when its scenario
/// was refused before it could run.
enum class CaseStatus { converged, not_converged, limit_cycle, non_finite, invalid };

/// "converged", "not_converged", "limit_cycle", "non_finite", "invalid".
[[nodiscard]] std::string_view to_string(CaseStatus status) noexcept;

/// True for non_finite and invalid: those rows are counted as failed and left out of the
/// statistics.
[[nodiscard]] constexpr bool failed(CaseStatus status) noexcept {
  return status == CaseStatus::non_finite || status == CaseStatus::invalid;
}

/// The metric columns of cases.csv and summary.json, in order: the keys of
/// trackline::metric_fields (itae_we, iae_y, itae_y, final_abs_y, final_abs_we,
/// tail_max_abs_y, max_abs_rudder, total_rudder_variation; docs/cli.md explains each).
inline constexpr auto sweep_metric_names = [] {
  std::array<std::string_view, metric_fields.size()> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = metric_fields[i].key;
  return names;
}();

/// One row of cases.csv: one case run with one controller.
struct CaseRow {
  std::size_t case_index = 0;
  ControllerType controller = ControllerType::fdo_tlc;
  std::vector<std::string> values;  ///< the varied values as cases.csv cells (cell_text)
  CaseStatus status = CaseStatus::invalid;
  /// In sweep_metric_names order; NaN where the run has none (an invalid case has none, a
  /// non-finite run no final or tail values).
  std::array<double, sweep_metric_names.size()> metrics{};
  std::int64_t steps = 0;  ///< steps completed (0 if invalid)
  std::string reason;      ///< why it failed; empty unless failed(status)
  /// The key paths of the scenario warnings of this case that the base scenario does not
  /// have (a drawn heading the reader wrapped), in key order; `run` prints them, a sweep
  /// counts them (summary.json's "warnings").
  std::vector<std::string> warnings;
  friend bool operator==(const CaseRow&, const CaseRow&) = default;
};

/// Builds case `index` with `controller` (SweepSpec::case_scenario) and runs it. A scenario
/// the rules refuse gives an `invalid` row whose reason is the parser's "key.path: problem"; a non-finite run gives a
/// `non_finite` row naming the step and time. Neither throws.
[[nodiscard]] CaseRow run_case(const SweepSpec& spec, std::size_t index, ControllerType controller);

/// Where a running sweep is, for a progress display.
struct SweepProgress {
  std::size_t runs_done = 0;   ///< case-controller runs finished
  std::size_t runs = 0;        ///< all runs of this shard
  std::size_t cases_done = 0;  ///< cases with every controller finished
  std::size_t cases = 0;       ///< cases of this shard
  std::chrono::steady_clock::duration elapsed{};
};

/// Runs the cases of `shard` on `jobs` threads (parallel_for over the runs), each result
/// stored in its own slot, so the rows do not depend on `jobs` or on scheduling. `progress`, if given, is called on the
/// calling thread about four times a second and once at the end.
/// @return the rows in case order, each case's controllers in the spec's order.
/// @throws whatever a run throws other than a scenario refusal (a bug, out of memory), after
/// the other threads have stopped.
/// The runs go in chunks (sweep_chunk_runs), the cases of one structure in each run together in
/// SIMD lanes `lanes` wide (simulate_batch, sim/assembly.hpp: 0 the machine's widest, 1 one
/// case at a time); the rows do not depend on `lanes` either.
[[nodiscard]] std::vector<CaseRow> run_sweep(const SweepSpec& spec, const Shard& shard, unsigned jobs,
                                             const std::function<void(const SweepProgress&)>& progress = {},
                                             std::size_t lanes = 0);

/// The runs of one chunk of a sweep of `runs` runs on `jobs` threads with lanes `lanes`
/// wide: about four chunks per thread, at least a lane width, at most max_sweep_chunk_runs
/// (1 with lanes = 1: each run alone, as before the batch engine).
[[nodiscard]] std::size_t sweep_chunk_runs(std::size_t runs, unsigned jobs, std::size_t lanes) noexcept;
inline constexpr std::size_t max_sweep_chunk_runs = 64;

/// One scenario's run of simulate_batch_guarded: its result, or the message of the
/// ParameterError that refused one of its parts at their construction.
struct GuardedRun {
  std::optional<RunResult> result;
  std::string refusal;
};

/// simulate_batch(batch, lanes) (sim/assembly.hpp); when a part is refused at its construction
/// (a ParameterError), the scenarios one by one instead, so that a refusal is that scenario's
/// alone. What a sweep's chunk and a tuning candidate's cases run through.
[[nodiscard]] std::vector<GuardedRun> simulate_batch_guarded(std::span<const Validated<Scenario>* const> batch,
                                                             std::size_t lanes);

/// The cost of run_sweep(spec, shard) (output/cost.hpp): each controller on up to
/// estimated_sweep_cases cases spread evenly over the shard, scaled to its case count (a
/// case the spec makes invalid costs nothing). The rows' memory has its own limits.
[[nodiscard]] RunCost estimate_sweep(const SweepSpec& spec, const Shard& shard);
inline constexpr std::size_t estimated_sweep_cases = 64;

// ---- results -----------------------------------------------------------------------------

/// What identifies a sweep result besides its rows; written as shard.json.
struct SweepInfo {
  std::string spec_hash;                    ///< SweepSpec::hash
  std::string version;                      ///< the trackline version that computed the rows
  std::size_t cases = 0;                    ///< cases of the whole sweep (all shards)
  std::vector<ControllerType> controllers;  ///< in the spec's order
  std::vector<std::string> parameters;      ///< the varied key paths, in the spec's order
  Shard shard;                              ///< which cases the rows are; merged results are 0/1
  /// The metrics' names (SweepSpec::yaw_input); shard.json's `yaw_input`, written only when it
  /// is not the rudder, so that a ship's sweep files are what they were.
  YawInput yaw_input = rudder_angle_input;
  /// SweepSpec::metric; shard.json's `metric`, written only when it is not itae_we.
  std::size_t metric = 0;
  friend bool operator==(const SweepInfo&, const SweepInfo&) = default;
};

/// The information of a sweep of `spec` over `shard`, computed by trackline `version`.
[[nodiscard]] SweepInfo sweep_info(const SweepSpec& spec, const Shard& shard, std::string version);

/// The columns of cases.csv: case, controller, the key paths, status, the metrics (named for
/// `input`: max_abs_yaw_moment for the Otter), steps, reason.
[[nodiscard]] std::vector<std::string> sweep_columns(const std::vector<std::string>& parameters,
                                                     const YawInput& input = rudder_angle_input);

/// The rows as cases.csv. Numbers in the shortest text that reads back to the same double,
/// so statistics recomputed from the file are bit-identical; an invalid row's metrics and
/// steps are empty; a cell with a comma, quote or line break is quoted (RFC 4180).
[[nodiscard]] std::string cases_csv(const std::vector<std::string>& parameters, const std::vector<CaseRow>& rows,
                                    const YawInput& input = rudder_angle_input);

/// The rows as the struct `cases` of cases.mat: one n-by-1 field per cases.csv column, named
/// through mat_name (a key path "vessel.T" is the field vessel_T, the keyword "case" is case_)
/// and holding the same values: case, the metrics and steps as doubles (NaN where cases.csv has an empty cell), controller,
/// status and reason as cell columns of text, and each varied key's column as doubles when
/// every one of its cells is a number, else as text.
[[nodiscard]] MatValue cases_mat(const std::vector<std::string>& parameters, const std::vector<CaseRow>& rows,
                                 const YawInput& input = rudder_angle_input);

/// rows.json: format ("trackline-sweep-rows/1"), spec_hash and the rows, each with case,
/// controller, values (key path -> cases.csv cell), status, metrics (name -> value), steps and
/// reason. What `trackline merge` reads back, so that no CSV has to be parsed: finite
/// metrics are JSON numbers that read back to the same bits, NaN is null and the infinities
/// are "inf" and "-inf" (JSON has neither).
[[nodiscard]] Json rows_json(const SweepInfo& info, const std::vector<CaseRow>& rows);

/// Reads rows.json back. `file` names it in messages; `info` is its shard.json's.
/// @throws ScenarioError "file: rows[i].key: problem" on anything unexpected: another
/// spec_hash, unknown or missing keys, a value of the wrong kind, the values not of
/// `info.parameters`, a reason where none belongs or none where one does.
[[nodiscard]] std::vector<CaseRow> parse_rows_json(std::string_view text, const std::string& file,
                                                   const SweepInfo& info);

/// summary.json: spec_hash, cases, the quantile method and, per controller in order, the
/// number of rows, of failed rows, of rows per status, and for each metric the Statistics
/// (count, mean, std, min, max, q05, q25, q50, q75, q95) over the rows that did not fail.
/// Depends only on `info.spec_hash` and the rows, so a merged result equals the unsharded one.
[[nodiscard]] Json sweep_summary(const SweepInfo& info, const std::vector<CaseRow>& rows);

/// shard.json: format, spec_hash, trackline version, cases, controllers, parameters, shard,
/// shards and the number of rows written beside it.
[[nodiscard]] Json shard_json(const SweepInfo& info, std::size_t rows);

/// Reads shard.json back; also returns its row count.
/// @throws ScenarioError naming the file and key on anything unexpected.
[[nodiscard]] std::pair<SweepInfo, std::size_t> parse_shard_json(std::string_view text, const std::string& file);

/// One directory written by `trackline sweep` (or merge), as read back.
struct SweepPart {
  std::string directory;  ///< for messages
  SweepInfo info;
  std::vector<CaseRow> rows;
};

/// Reads DIR/shard.json and DIR/rows.json (cases.csv, written beside them, is for people and
/// other programs; it is not read back).
/// @throws InputError if either cannot be read; ScenarioError if either is malformed or they disagree.
[[nodiscard]] SweepPart read_sweep_part(const std::filesystem::path& directory);

/// Joins shards into the result of the unsharded sweep: the same spec hash, version,
/// controllers, parameters and shard count, and together every case with every controller
/// exactly once. The rows come out in case order, as run_sweep gives them.
/// @throws ScenarioError naming the offending directory, or the missing shards and cases.
[[nodiscard]] SweepPart merge_sweep_parts(const std::vector<SweepPart>& parts);

/// What write_sweep_outputs wrote.
struct SweepOutputs {
  std::vector<std::filesystem::path> files;  ///< every final name, in writing order
  bool figure_rendered = false;              ///< gnuplot drew itae.png and itae.svg
  std::string figure_failure;                ///< why gnuplot did not draw them; empty if it did or did not run
  std::filesystem::path script;              ///< the figure's gnuplot script; empty when none was written
  Json summary;                              ///< the content of summary.json
};

/// Writes DIR/cases.csv, DIR/rows.json, DIR/summary.json, DIR/shard.json and the ITAE distribution figure
/// (DIR/itae.gp; with `gnuplot`, also DIR/itae.png and DIR/itae.svg, drawn from the
/// temporaries), all as one batch: every file or none. With `formats.mat` also DIR/cases.mat,
/// the structs `cases` (cases_mat) and `summary` (summary.json, null as NaN); without
/// `formats.csv` neither cases.csv nor the figure, whose script reads it. With `manifest`,
/// DIR/manifest.json is the batch's last file (io::add_manifest: `manifest` with the files'
/// sizes and SHA-256).
/// gnuplot gets `figure_timeout_s` (run_gnuplot); a figure it fails to draw costs only itself,
/// its reason in SweepOutputs::figure_failure.
/// @throws OutputError if a file cannot be written.
SweepOutputs write_sweep_outputs(const std::filesystem::path& dir, const SweepInfo& info,
                                 const std::vector<CaseRow>& rows, const std::optional<std::filesystem::path>& gnuplot,
                                 std::optional<Json> manifest = std::nullopt, DataFormats formats = {},
                                 double figure_timeout_s = default_figure_timeout_s);

}  // namespace trackline::io
