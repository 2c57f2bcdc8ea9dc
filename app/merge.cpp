/// @file
/// `trackline merge DIR... [--out DIR]`: join the outputs of `trackline sweep --shard K/N`
/// into the result of the unsharded sweep (docs/sweep.md).

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "trackline/output/report.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

/// The command line of `trackline merge`.
struct MergeOptions {
  std::vector<std::string> parts;
  std::string out = "out/sweep";
  bool no_figures = false;
  std::string format = "csv";
};

ExitCode merge(const MergeOptions& options) {
  std::vector<io::SweepPart> parts;
  for (const std::string& dir : options.parts) parts.push_back(io::read_sweep_part(dir));
  const io::SweepPart merged = io::merge_sweep_parts(parts);
  std::cout << "merged " << parts.size() << (parts.size() == 1 ? " directory: " : " directories: ") << merged.info.cases
            << " cases x " << merged.info.controllers.size() << " controllers (spec_hash "
            << io::terminal_text(merged.info.spec_hash) << ")\n";
  io::Json manifest = manifest_for("merge");
  io::Json inputs = io::Json::array();
  for (const std::string& dir : options.parts) {
    // A shard's own manifest says how it was made; shard.json is what merge checked.
    const fs::path shard_manifest = fs::path(dir) / "manifest.json";
    io::Json part = {{"directory", dir}, {"shard", input_record(fs::path(dir) / "shard.json")}};
    if (fs::exists(shard_manifest)) part["manifest"] = input_record(shard_manifest);
    inputs.push_back(std::move(part));
  }
  manifest["inputs"] = {{"shards", std::move(inputs)}};
  manifest["options"] = output_options(options.no_figures, options.format);
  return report_sweep_result(options.out, merged.info, merged.rows, options.no_figures, std::move(manifest),
                             chosen_formats(options.format));
}

}  // namespace

Command add_merge(CLI::App& parent) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* app = parent.add_subcommand(
      "merge", "Join the shards of a sweep (trackline sweep --shard K/N) into the result of the whole sweep");
  app->footer(
      "\nEach DIR holds the rows.json and shard.json of one shard. The shards must come from the same spec (and "
      "trackline version) and together hold every case once; otherwise nothing is written and the exit code is 65. "
      "Writes DIR/cases.csv, DIR/rows.json, DIR/summary.json, DIR/shard.json and the ITAE figure exactly as the unsharded sweep "
      "would (cases.csv and summary.json byte for byte); exit 1 if a case failed.\n");
  app->add_option("DIR", options->parts, "Shard directories, in any order")->required();
  app->add_option("--out", options->out, "Output directory, created if missing")
      ->type_name("DIR")
      ->capture_default_str();
  app->add_flag("--no-figures", options->no_figures, "Write the figure's gnuplot script but do not run gnuplot");
  add_format_option(*app, options->format);
  return {app, [options] { return merge(*options); }};
}

}  // namespace trackline::cli
