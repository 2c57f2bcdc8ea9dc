#pragma once
/// @file
/// The subcommands of the trackline CLI (one file each) and the few helpers they share.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "exit_code.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/mat.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/output/cost.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::cli {

/// A subcommand: its CLI11 app (to see whether it was chosen) and the action to run once
/// the whole command line has parsed. Actions throw on error; only main catches.
struct Command {
  CLI::App* app;
  std::function<ExitCode()> run;
};

/// A subcommand being set up: its CLI11 app and the options its arguments write into, which
/// its action reads once the whole command line has parsed (so both hold them).
template <class Options>
struct Subcommand {
  CLI::App* app;
  std::shared_ptr<Options> options;
};

/// Adds the subcommand `name` to `parent` with default-constructed Options: `description` is
/// its line in the list of commands, `footer` what its --help prints below the options.
template <class Options>
[[nodiscard]] Subcommand<Options> add_subcommand(CLI::App& parent, const std::string& name,
                                                 const std::string& description, const std::string& footer) {
  CLI::App* app = parent.add_subcommand(name, description);
  app->footer(footer);
  return {app, std::make_shared<Options>()};
}

/// `trackline reproduce`: the paper's Table 2 and Figures 4-6 (reproduce.cpp).
[[nodiscard]] Command add_reproduce(CLI::App& parent);
/// `trackline run SCENARIO`: simulate one scenario file (run.cpp).
[[nodiscard]] Command add_run(CLI::App& parent);
/// `trackline compare SCENARIO`: one scenario with several controllers (compare.cpp).
[[nodiscard]] Command add_compare(CLI::App& parent);
/// `trackline check SCENARIO`: validate and print the resolved scenario (check.cpp).
[[nodiscard]] Command add_check(CLI::App& parent);
/// `trackline design SCENARIO`: the gains of the scenario's controller and their reasons (design.cpp).
[[nodiscard]] Command add_design(CLI::App& parent);
/// `trackline tune SCENARIO|SPEC`: the controller's gains searched numerically with NLopt (tune.cpp).
[[nodiscard]] Command add_tune(CLI::App& parent);
/// `trackline defaults`: print a commented default scenario (defaults.cpp).
[[nodiscard]] Command add_defaults(CLI::App& parent);
/// `trackline sweep SPEC`: a batch study over a grid or Monte Carlo draws (sweep.cpp).
[[nodiscard]] Command add_sweep(CLI::App& parent);
/// `trackline merge DIR...`: join the shards of a sweep (merge.cpp).
[[nodiscard]] Command add_merge(CLI::App& parent);
/// `trackline manoeuvre TRIAL SCENARIO`: a turning circle or zig-zag on the scenario's vessel (manoeuvre.cpp).
[[nodiscard]] Command add_manoeuvre(CLI::App& parent);
/// `trackline identify SCENARIO`: a Nomoto design model fitted to a zig-zag of the scenario's vessel (identify.cpp).
[[nodiscard]] Command add_identify(CLI::App& parent);
/// `trackline report DIR`: a run, compare or sweep directory as one HTML page (report.cpp).
[[nodiscard]] Command add_report(CLI::App& parent);

/// Writes a sweep result into `dir` (io::write_sweep_outputs in `formats`, gnuplot unless
/// `no_figures`), with `manifest` as DIR/manifest.json, prints its per-controller ITAE table
/// and what was written, and says how many runs failed.
/// @return run_failed if any run failed, else success. Shared by sweep and merge (sweep.cpp).
/// `heading` is printed first, once the files are committed (nothing on stdout claims
/// success before they exist).
[[nodiscard]] ExitCode report_sweep_result(const std::filesystem::path& dir, const io::SweepInfo& info,
                                           const std::vector<io::CaseRow>& rows, bool no_figures,
                                           io::Json manifest, io::DataFormats formats = {},
                                           const std::string& heading = {});

/// One figure of a command: the file stem of its script and renderings, the script's text
/// (an io::gnuplot_*_script), and the data files the script reads as data1, data2, ... (final
/// names; their temporaries in the batch must be complete on disk before add_figures).
struct Figure {
  std::string name;
  std::string script;
  std::vector<std::filesystem::path> data;
};

/// Adds DIR/<name>.gp of every figure to `batch`. Unless `no_figures` or gnuplot is not on
/// PATH, runs gnuplot on all of them at once, pointed at the temporaries of their data, to
/// write DIR/<name>.png and DIR/<name>.svg into the batch, so that the figures appear with the
/// data or not at all. The one way the CLI renders figures (figures.cpp).
/// @return whether the figures were rendered.
/// @throws OutputError (write) if a script cannot be written or gnuplot fails.
bool add_figures(io::OutputBatch& batch, const std::filesystem::path& dir, const std::vector<Figure>& figures,
                 bool no_figures);

/// Adds `--figure-timeout SECONDS` (default io::default_figure_timeout_s): how long gnuplot may
/// take on a command's figures before it is killed and the figures reported missing (exit 69).
/// To every command that renders figures (figures.cpp).
void add_figure_timeout_option(CLI::App& command);

/// The --figure-timeout in force [s], for every io::run_gnuplot of this process (figures.cpp).
[[nodiscard]] double figure_timeout() noexcept;

/// Records why a figure was not rendered, for main to report before it exits 69. Thread-safe.
void add_figure_failure(std::string reason);
/// The reasons add_figure_failure recorded so far, in order (figures.cpp).
[[nodiscard]] std::vector<std::string> figure_failures();

/// Installs the SIGINT, SIGTERM and SIGHUP handler that makes an interrupted command leave
/// nothing behind: io::clean_up_after_interrupt (kills every running gnuplot, unlinks every
/// temporary of every live batch), then the default disposition and the signal re-raised, so
/// the shell sees 130/143/129. Call once, from main, before any batch exists (interrupts.cpp).
void install_interrupt_cleanup();

/// After the batch of add_figures is committed: if the figures `names` were wanted but gnuplot
/// was missing, says so on stderr with the commands that render them.
void report_figures(const std::filesystem::path& dir, const std::vector<std::string>& names, bool rendered,
                    bool no_figures);

/// The stride [rows] that plots about 2600 points of a curve recorded every
/// max(`interval`, `step`) [s] over `duration` [s]: finer than the pixels, and an SVG of a few
/// hundred kB.
[[nodiscard]] int figure_stride(double duration, double interval, double step);

/// Adds to `batch` the gnuplot scripts DIR/route.gp and DIR/signals.gp of the runs of
/// `scenario` whose trajectory CSVs are `curves` (final names; their temporaries in `batch`
/// must be complete on disk) and whose tracks span `extent`. Unless `no_figures` or gnuplot is
/// not on PATH, runs gnuplot on them to write DIR/route.{png,svg} and DIR/signals.{png,svg}
/// into the batch. Shared by run and compare (figures.cpp).
/// @return whether the figures were rendered.
/// @throws OutputError (write) if a script cannot be written or gnuplot fails.
bool add_route_figures(io::OutputBatch& batch, const std::filesystem::path& dir, const Scenario& scenario,
                       const std::vector<io::FigureCurve>& curves, const io::TrackExtent& extent, bool no_figures);

/// After the batch of add_route_figures is committed: if the figures were wanted but gnuplot
/// was missing, says so on stderr with the command that renders them.
void report_route_figures(const std::filesystem::path& dir, bool rendered, bool no_figures);

/// Adds `--format csv|mat|both` (default csv) writing into `format` (formats.cpp).
void add_format_option(CLI::App& command, std::string& format);

/// The files `format`, a word add_format_option admitted, asks for.
[[nodiscard]] io::DataFormats chosen_formats(const std::string& format);

/// Adds to `batch` the MAT file `file` of a run: the struct `trajectory` (one column per
/// trajectory CSV column, the same numbers, named for the vessel's yaw input `input`) and the
/// struct `summary` (summary.json's keys, null as NaN).
/// @throws OutputError (write) if it cannot be written.
void add_run_mat(io::OutputBatch& batch, const std::filesystem::path& file, const io::Json& summary,
                 const std::vector<Sample>& samples, const YawInput& input);

/// Adds the repeatable `--set key.path=value` option.
void add_set_option(CLI::App& command, std::vector<std::string>& overrides);

/// A check for a numeric option: a finite number, so that `nan` or `inf` is a usage error
/// (exit 64) rather than read as "not given" (`--rudder nan` ran the 35 degree default).
[[nodiscard]] CLI::Validator finite_number();

/// Reads and validates a scenario with `--set` overrides, and prints the parser's notes
/// and warnings to stderr. A closed loop runs its `validated()`: checked once, here.
/// @throws io::InputError, io::ScenarioError, ParameterError.
[[nodiscard]] io::LoadedScenario load_scenario_reporting(const std::string& file, const std::vector<std::string>& overrides,
                                               ScenarioUse use = ScenarioUse::closed_loop);

// ---- provenance (provenance.cpp; docs/cli.md, "Provenance") -------------------------------

/// Records the command line and the start time for the manifests: main, before parsing.
void record_invocation(int argc, const char* const* argv);

/// The opening of a DIR/manifest.json of `command`: format, trackline version and git
/// revision, command name, command line, working directory and start time. The command adds
/// its inputs and options; io::add_manifest the end time and the files.
[[nodiscard]] io::Json manifest_for(std::string_view command);

/// {"file": ..., "sha256": ...} of an input file, its bytes as read now.
/// @throws io::InputError if it cannot be read.
[[nodiscard]] io::Json input_record(const std::filesystem::path& file);

/// Adds to `manifest` what replays a run of `scenario`: "overrides" (as given, for the record:
/// the scenario already has them), "scenario" (the resolved scenario as YAML, every key) and
/// "seeds" (every key named seed, by key path, with its value).
void record_scenario(io::Json& manifest, const Scenario& scenario, const io::Json& overrides);

/// Reads the manifest given to `--from` and checks that it is a trackline manifest of
/// `command`.
/// @throws io::InputError if it cannot be read; io::ScenarioError naming the file and key if
/// it is not a manifest or one of another command.
[[nodiscard]] io::Json read_manifest(const std::string& file, std::string_view command);

/// After a replay's outputs are committed to `dir`: says on stderr whether each file is
/// byte-identical to the one the --from manifest recorded (SHA-256 of the new outputs, read
/// back from dir/manifest.json, against the recorded ones), naming those that differ or are
/// new or missing. Does nothing when the command was not a replay. The recorded manifest is
/// data: its paths are only compared as text, never opened.
void report_replay(const std::filesystem::path& dir);

/// The string, flag or object a --from manifest holds at `key_path` (its last component
/// looked up in `object`; the whole path names it in messages).
/// @throws io::ScenarioError "FILE: key_path: missing" or "... must be a string" etc.
[[nodiscard]] std::string manifest_string(const io::Json& object, const std::string& file, const std::string& key_path);
[[nodiscard]] bool manifest_flag(const io::Json& object, const std::string& file, const std::string& key_path);
[[nodiscard]] const io::Json& manifest_object(const io::Json& object, const std::string& file,
                                              const std::string& key_path);

/// The scenario a manifest recorded, parsed and validated as a scenario file would be, with
/// the parser's notes and warnings on stderr.
/// @throws io::ScenarioError as manifest_string and parse_scenario.
[[nodiscard]] Validated<Scenario> replay_scenario(const io::Json& manifest, const std::string& file);

/// The "inputs" of a replay's manifest: the manifest it replays (file and SHA-256) and that
/// manifest's own inputs.
[[nodiscard]] io::Json replay_inputs(const io::Json& manifest, const std::string& file);

/// The options every data-writing command records: {"no_figures", "format"}.
[[nodiscard]] io::Json output_options(bool no_figures, const std::string& format);

/// Reads back what output_options recorded in a --from manifest's "options".
/// @throws io::ScenarioError naming the file and key if either is missing or invalid.
void replay_output_options(const io::Json& manifest, const std::string& file, bool& no_figures, std::string& format);

/// Adds `--from MANIFEST` to `command`: replay a manifest instead of reading `input` (the
/// SCENARIO or SPEC argument). Either `input` or --from must be given; the options in
/// `recorded` come from the manifest, so they cannot be given with --from.
void add_from_option(CLI::App& command, std::string& from, CLI::Option* input,
                     const std::vector<CLI::Option*>& recorded);

/// Writes "trackline: <message>" to stderr: the one format of every diagnostic.
void print_diagnostic(const std::string& message);

/// `path` as stdout shows it: io::terminal_text of its text (no raw control bytes).
[[nodiscard]] std::string shown(const std::filesystem::path& path);

/// Says on stderr that `result`, a non_finite run, became non-finite, at which step and
/// time, and that `details` (the file that records the failure) has more; `who` (e.g. the
/// controller's display name) leads the message unless empty. Shared by run and compare.
void report_non_finite(const RunResult& result, const std::filesystem::path& details, const std::string& who = "");

/// The cost limits of every command that simulates (output/cost.hpp): refuses `cost` above them
/// unless `allow_long` (--allow-long), exit 65 with the estimate; with it, warns on stderr.
void check_cost(const io::RunCost& cost, std::string_view what, bool allow_long);

/// Adds `--allow-long` to `command`: run past the cost limits (check_cost).
void add_allow_long_option(CLI::App& command, bool& allow_long);

/// Adds `--out DIR` to `command`, writing into `out`; `text` is its help.
CLI::Option* add_out_option(CLI::App& command, std::string& out,
                            const std::string& text = "Output directory, created if missing");

/// Adds `--no-figures` (help `text`) writing into `no_figures`, then `--figure-timeout`: the
/// two options of every command that renders figures with gnuplot.
/// @return the --no-figures flag.
CLI::Option* add_figure_options(CLI::App& command, bool& no_figures,
                                const std::string& text = "Write the gnuplot scripts but do not run gnuplot");

/// Adds `--jobs N` (1 to `most`, default `jobs`'s value) writing into `jobs`; `text` is its help.
/// --lanes auto|off|2|4|8 into `lanes` (0 for auto: the machine's widest; 1 for off: one
/// case at a time): how many cases of one structure run together in SIMD lanes
/// (sim/batch.hpp). The results do not depend on it.
void add_lanes_option(CLI::App& command, std::size_t& lanes);
void add_jobs_option(CLI::App& command, unsigned& jobs, unsigned most = 64,
                     const std::string& text = "Runs in parallel (results do not depend on it)");

/// Adds the required positional SCENARIO (a scenario file), writing into `scenario`.
void add_scenario_argument(CLI::App& command, std::string& scenario);

/// Adds the positional SCENARIO of a command that `--from MANIFEST` can replay instead (so not
/// required here: add_from_option requires one of the two), writing into `scenario`.
CLI::Option* add_replayable_scenario_argument(CLI::App& command, std::string& scenario);

}  // namespace trackline::cli
