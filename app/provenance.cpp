/// @file
/// DIR/manifest.json of every command that writes a directory, and `--from` replays
/// (docs/cli.md, "Provenance"). The writing half is io::add_manifest (output/manifest.hpp);
/// this file fills in what the CLI knows: the command line, the inputs and the options.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/version.hpp"

namespace trackline::cli {
namespace {

namespace fs = std::filesystem;

/// What main recorded before parsing.
struct Invocation {
  std::vector<std::string> arguments;
  std::chrono::system_clock::time_point started = std::chrono::system_clock::now();
};

Invocation& invocation() {
  static Invocation recorded;
  return recorded;
}

/// Every number keyed "seed" in `scenario`'s field tables, by key path ("sea.current.seed"),
/// in file order: read from the typed scenario itself, not from its YAML text loaded again
/// past the strict reader.
io::Json seeds_of(const Scenario& scenario) {
  io::Json seeds = io::Json::object();
  for_each_number(scenario, [&](const std::string& path, const auto& field, const auto& owner) {
    // A seed is an integer in [0, 2^53] (the scenario rules), so the double is exact.
    if (field.key == "seed") seeds[path] = static_cast<std::uint64_t>(field.get(owner));
  });
  return seeds;
}

[[noreturn]] void bad_manifest(const std::string& file, const std::string& key, const std::string& problem) {
  throw io::ScenarioError(file, 0, 0, key, problem);
}

/// What a --from manifest recorded of its outputs: path -> SHA-256, for report_replay. One
/// command runs per process, so one replay.
struct ReplayRecord {
  bool active = false;
  std::string file;                          ///< the manifest replayed, for messages
  std::map<std::string, std::string> files;  ///< its "files": path -> sha256
  std::string unusable;                      ///< why its file list cannot be compared, if it cannot
};

ReplayRecord& replay_record() {
  static ReplayRecord record;
  return record;
}

bool is_sha256_hex(const std::string& text) {
  return text.size() == 64 && std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

/// The "files" list of a manifest (trackline's format: objects with a string path and a
/// SHA-256 in hex) as path -> sha256; nullopt, with `why`, when it is anything else.
std::optional<std::map<std::string, std::string>> recorded_files(const io::Json& manifest, std::string& why) {
  const auto list = manifest.find("files");
  if (list == manifest.end() || !list->is_array()) {
    why = "it has no list of files";
    return std::nullopt;
  }
  std::map<std::string, std::string> files;
  for (const io::Json& entry : *list) {
    if (!(entry.is_object() && entry.contains("path") && entry.at("path").is_string() && entry.contains("sha256") &&
          entry.at("sha256").is_string() && is_sha256_hex(entry.at("sha256").get<std::string>()))) {
      why = "an entry of its list of files is not {path, bytes, sha256}";
      return std::nullopt;
    }
    if (!files.emplace(entry.at("path").get<std::string>(), entry.at("sha256").get<std::string>()).second) {
      why = "its list of files names a path twice";
      return std::nullopt;
    }
  }
  return files;
}

/// Warns when the manifest was written by another trackline version or revision: a replay
/// then need not give the same bytes.
void check_recorded_version(const io::Json& manifest, const std::string& file) {
  std::string recorded_version = "unknown", recorded_revision = "unknown";
  if (const auto t = manifest.find("trackline"); t != manifest.end() && t->is_object()) {
    if (t->contains("version") && t->at("version").is_string()) recorded_version = t->at("version").get<std::string>();
    if (t->contains("revision") && t->at("revision").is_string())
      recorded_revision = t->at("revision").get<std::string>();
  }
  if (recorded_version != version || recorded_revision != build_revision())
    print_diagnostic("warning: " + file + " was written by trackline " + recorded_version + " (revision " +
                     recorded_revision + "); this is trackline " + std::string(version) + " (revision " +
                     std::string(build_revision()) + "): the replay's outputs may differ");
}

}  // namespace

void record_invocation(int argc, const char* const* argv) {
  Invocation& recorded = invocation();
  recorded.arguments.assign(argv, argv + argc);
  recorded.started = std::chrono::system_clock::now();
}

io::Json manifest_for(std::string_view command) {
  std::error_code error;
  const fs::path cwd = fs::current_path(error);
  io::Json manifest;
  manifest["format"] = std::string(io::manifest_format);
  manifest["trackline"] = {{"version", std::string(version)}, {"revision", std::string(build_revision())}};
  manifest["command"] = std::string(command);
  manifest["command_line"] = invocation().arguments;
  manifest["working_directory"] = error ? std::string() : cwd.string();
  manifest["started"] = io::utc_timestamp(invocation().started);
  return manifest;
}

io::Json input_record(const fs::path& file) {
  // The inputs recorded are the scenario and spec files, already read within
  // scenario_max_bytes; a file swapped since for a larger one (or /dev/zero) is refused, not
  // read until memory runs out.
  std::string bytes;
  try {
    bytes = io::detail::read_text_file(file, "input", io::scenario_max_bytes);
  } catch (const io::ScenarioError& e) {
    throw io::InputError("cannot read '" + file.string() + "' to record it in the manifest: " + e.problem());
  }
  return {{"file", file.string()}, {"sha256", io::sha256_hex(bytes)}};
}

void record_scenario(io::Json& manifest, const Scenario& scenario, const io::Json& overrides) {
  manifest["overrides"] = overrides;
  manifest["scenario"] = io::to_yaml(scenario, false);
  manifest["seeds"] = seeds_of(scenario);
}

io::Json read_manifest(const std::string& file, std::string_view command) {
  // The one bounded strict JSON reader (scenario/json_reader.hpp): size, nesting and
  // duplicate keys are checked before a value is used.
  io::Json manifest;
  try {
    manifest = io::detail::read_json_file(file, "manifest", io::detail::manifest_json_limits);
  } catch (const io::ScenarioError& e) {
    throw io::ScenarioError(e.file(), e.line(), e.column(), e.key_path(), e.problem() + ": not a trackline manifest");
  }
  if (!manifest.is_object()) bad_manifest(file, "", "not a JSON object: not a trackline manifest");
  if (manifest_string(manifest, file, "format") != io::manifest_format)
    bad_manifest(file, "format", "'" + manifest["format"].get<std::string>() + "' is not " +
                                     std::string(io::manifest_format));
  const std::string recorded = manifest_string(manifest, file, "command");
  if (recorded != command)
    bad_manifest(file, "command", "the manifest of a '" + recorded + "', not of a '" + std::string(command) +
                                      "': replay it with trackline " + recorded + " --from");
  check_recorded_version(manifest, file);
  ReplayRecord& replay = replay_record();
  replay.active = true;
  replay.file = file;
  if (auto files = recorded_files(manifest, replay.unusable)) replay.files = std::move(*files);
  return manifest;
}

void report_replay(const fs::path& dir) {
  const ReplayRecord& replay = replay_record();
  if (!replay.active) return;
  if (!replay.unusable.empty()) {
    print_diagnostic("warning: replay: cannot compare the outputs with " + replay.file + ": " + replay.unusable);
    return;
  }
  // The manifest just committed is trackline's own, read back through the bounded reader.
  std::string why;
  std::optional<std::map<std::string, std::string>> written;
  try {
    written = recorded_files(io::detail::read_json_file(dir / "manifest.json", "manifest", io::detail::manifest_json_limits), why);
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!written) {
    print_diagnostic("warning: replay: cannot read back " + (dir / "manifest.json").string() + ": " + why);
    return;
  }
  // Figures are not compared: a gnuplot script names the directory it was written to (a
  // replay into a new --out, the only kind item 2 of issue 21 allows, always differs there),
  // and a rendered SVG/PNG is gnuplot's, not trackline's numbers (as in
  // scripts/check-determinism.sh).
  const auto is_figure = [](const std::string& path) {
    const std::string extension = fs::path(path).extension().string();
    return extension == ".gp" || extension == ".svg" || extension == ".png";
  };
  std::size_t figures = 0;
  for (auto it = written->begin(); it != written->end();) {
    if (is_figure(it->first)) {
      ++figures;
      it = written->erase(it);
    } else {
      ++it;
    }
  }
  const std::string figures_note =
      figures == 0 ? std::string()
                   : " (" + std::to_string(figures) + (figures == 1 ? " figure file" : " figure files") +
                         " not compared: scripts name their directory, renderings are gnuplot's)";
  std::vector<std::string> differ;
  for (const auto& [path, sha256] : *written) {
    const auto it = replay.files.find(path);
    if (it == replay.files.end())
      differ.push_back(path + " (not recorded)");
    else if (it->second != sha256)
      differ.push_back(path);
  }
  std::size_t total = written->size();
  for (const auto& [path, sha256] : replay.files)
    if (!is_figure(path) && !written->contains(path)) {
      differ.push_back(path + " (recorded, not written)");
      ++total;
    }
  if (differ.empty()) {
    print_diagnostic("replay: all " + std::to_string(written->size()) + " data files are identical to those " +
                     replay.file + " recorded (SHA-256)" + figures_note);
    return;
  }
  std::string list;
  for (const std::string& name : differ) list += (list.empty() ? "" : ", ") + name;
  print_diagnostic("warning: replay: " + std::to_string(differ.size()) + " of " + std::to_string(total) +
                   " data files differ from those " + replay.file + " recorded (SHA-256): " + list +
                   figures_note);
}

namespace {
/// The value a --from manifest holds at `key_path` (its last component looked up in
/// `object`), checked with `is_kind`; `kind` says what it must be in the message.
const io::Json& manifest_value(const io::Json& object, const std::string& file, const std::string& key_path,
                               bool (io::Json::*is_kind)() const noexcept, const char* kind) {
  const auto dot = key_path.rfind('.');
  const std::string leaf = dot == std::string::npos ? key_path : key_path.substr(dot + 1);
  if (!object.contains(leaf)) bad_manifest(file, key_path, "missing");
  const io::Json& value = object.at(leaf);
  if (!(value.*is_kind)()) bad_manifest(file, key_path, std::string("must be ") + kind);
  return value;
}
}  // namespace

std::string manifest_string(const io::Json& object, const std::string& file, const std::string& key) {
  return manifest_value(object, file, key, &io::Json::is_string, "a string").get<std::string>();
}

bool manifest_flag(const io::Json& object, const std::string& file, const std::string& key) {
  return manifest_value(object, file, key, &io::Json::is_boolean, "true or false").get<bool>();
}

const io::Json& manifest_object(const io::Json& object, const std::string& file, const std::string& key) {
  return manifest_value(object, file, key, &io::Json::is_object, "an object");
}

Validated<Scenario> replay_scenario(const io::Json& manifest, const std::string& file) {
  const std::string text = manifest_string(manifest, file, "scenario");
  const io::LoadedScenario loaded = io::parse_scenario(text, file + " (scenario)", {});
  for (const std::string& note : loaded.notes) print_diagnostic("note: " + note);
  for (const std::string& warning : loaded.warnings) print_diagnostic("warning: " + warning);
  return loaded.validated();
}

io::Json replay_inputs(const io::Json& manifest, const std::string& file) {
  io::Json inputs = {{"manifest", input_record(file)}};
  if (manifest.contains("inputs")) inputs["replayed_inputs"] = manifest.at("inputs");
  return inputs;
}

io::Json output_options(bool no_figures, const std::string& format) {
  return {{"no_figures", no_figures}, {"format", format}};
}

void replay_output_options(const io::Json& manifest, const std::string& file, bool& no_figures, std::string& format) {
  const io::Json& options = manifest_object(manifest, file, "options");
  no_figures = manifest_flag(options, file, "options.no_figures");
  format = manifest_string(options, file, "options.format");
  if (!io::parse_data_formats(format))
    throw io::ScenarioError(file, 0, 0, "options.format", "'" + format + "' is not csv, mat or both");
}

void add_from_option(CLI::App& command, std::string& from, CLI::Option* input, const std::vector<CLI::Option*>& recorded) {
  CLI::Option* option =
      command
          .add_option("--from", from,
                      "Run again what DIR/manifest.json recorded (its resolved inputs and options), into --out; the "
                      "outputs are byte-identical")
          ->type_name("MANIFEST");
  option->excludes(input);
  for (CLI::Option* other : recorded) option->excludes(other);
  const std::string input_name = input->get_name();
  command.parse_complete_callback([option, input, input_name] {
    if (option->count() == 0 && input->count() == 0)
      throw CLI::RequiredError(input_name + " or --from");
  });
}

}  // namespace trackline::cli
