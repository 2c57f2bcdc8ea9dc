/// @file
/// `trackline merge DIR... [--out DIR]`: join the outputs of `trackline sweep --shard K/N`
/// into the result of the unsharded sweep (docs/sweep.md).

#include <algorithm>
#include <filesystem>
#include <iterator>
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

/// Whether `inner` is `outer` or lies inside it (both made absolute and normal, symlinks
/// resolved as far as they exist).
bool inside(const fs::path& inner, const fs::path& outer) {
  const auto o = std::distance(outer.begin(), outer.end());
  return std::distance(inner.begin(), inner.end()) >= o && std::equal(outer.begin(), outer.end(), inner.begin());
}

/// A normal absolute path, symlinks resolved as far as it exists, without a trailing "/".
fs::path resolved(const std::string& dir) {
  std::error_code error;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), error);
  if (error) p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

/// --out naming a shard, or a directory that holds one or lies inside one, would overwrite
/// (or remove, as a stale file of the earlier run) the very input being merged: refused (64)
/// before anything is read or written.
void refuse_out_overlapping_inputs(const MergeOptions& options) {
  const fs::path out = resolved(options.out);
  for (const std::string& part : options.parts) {
    const fs::path input = resolved(part);
    if (inside(out, input) || inside(input, out)) {
      throw CLI::ValidationError("--out", "--out " + options.out + (out == input ? " is" : inside(out, input) ? " is inside" : " contains") +
                                              " the merge input " + part +
                                              "; its files would be overwritten: choose another --out");
    }
  }
}

ExitCode merge(const MergeOptions& options) {
  refuse_out_overlapping_inputs(options);
  std::vector<io::SweepPart> parts;
  for (const std::string& dir : options.parts) parts.push_back(io::read_sweep_part(dir));
  const io::SweepPart merged = io::merge_sweep_parts(parts);
  // Printed after the commit (report_sweep_result): nothing claims success before the files exist.
  const std::string heading = "merged " + std::to_string(parts.size()) +
                              (parts.size() == 1 ? " directory: " : " directories: ") +
                              std::to_string(merged.info.cases) + " cases x " +
                              std::to_string(merged.info.controllers.size()) + " controllers (spec_hash " +
                              io::terminal_text(merged.info.spec_hash) + ")\n";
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
  io::claim_output_directory(options.out);
  return report_sweep_result(options.out, merged.info, merged.rows, options.no_figures, std::move(manifest),
                             chosen_formats(options.format), heading);
}

}  // namespace

Command add_merge(CLI::App& parent) {
  const auto [app, options] = add_subcommand<MergeOptions>(
      parent, "merge", "Join the shards of a sweep (trackline sweep --shard K/N) into the result of the whole sweep",
      "\nEach DIR holds the rows.json and shard.json of one shard. The shards must come from the same spec (and "
      "trackline version) and together hold every case once; otherwise nothing is written and the exit code is 65. "
      "Writes DIR/cases.csv, DIR/rows.json, DIR/summary.json, DIR/shard.json and the ITAE figure exactly as the unsharded sweep "
      "would (cases.csv and summary.json byte for byte); exit 1 if a case failed.\n");
  app->add_option("DIR", options->parts, "Shard directories, in any order")->required();
  add_out_option(*app, options->out)->capture_default_str();
  add_figure_options(*app, options->no_figures, "Write the figure's gnuplot script but do not run gnuplot");
  add_format_option(*app, options->format);
  return {app, [options] { return merge(*options); }};
}

}  // namespace trackline::cli
