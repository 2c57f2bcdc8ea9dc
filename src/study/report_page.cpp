/// @file
/// The page of `trackline report DIR` (study/report_page.hpp): reads the directory, which is
/// data and never code, by bounded readers, and writes the page.

#include "trackline/study/report_page.hpp"

#include <optional>

#include "trackline/output/atomic_file.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/reader_error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/study/manoeuvre_summary.hpp"

namespace trackline::io {
namespace {

namespace fs = std::filesystem;

/// Files larger than this are not trackline's: gnuplot's SVGs are a few hundred kB, and a
/// cases.csv is shown by its first 20 cases (a million cases are ~150 MB). The JSON files
/// have the limits of the strict JSON reader (scenario/json_reader.hpp).
constexpr std::uintmax_t kMaxSvg = std::uintmax_t{32} << 20;
constexpr std::uintmax_t kMaxCasesCsv = std::uintmax_t{256} << 20;

/// `file`'s text parsed as JSON, by the one strict JSON reader.
/// @throws InputError if it cannot be read; ScenarioError naming it, with the line and
/// column, if it is not JSON, too large, too deep or has a key twice.
Json read_json(const fs::path& file, std::string_view what) {
  return detail::read_json_file(file, what, detail::summary_json_limits, nullptr, detail::FileKinds::regular_only);
}

bool is_object_with(const Json& j, const char* key) { return j.is_object() && j.contains(key); }

/// The kind of the directory and its summary (results.json for compare).
/// @throws InputError if DIR is missing or holds neither file; ScenarioError if the file
/// is malformed or is neither kind's.
std::pair<ReportKind, Json> read_summary(const fs::path& dir) {
  std::error_code error;
  if (!fs::exists(dir, error))
    throw InputError("cannot read output directory '" + dir.string() + "': no such directory");
  if (!fs::is_directory(dir, error))
    throw InputError("cannot read output directory '" + dir.string() + "': not a directory");
  const fs::path results = dir / "results.json";
  const fs::path summary = dir / "summary.json";
  const fs::path manoeuvre = dir / "manoeuvre.json";
  const fs::path identification = dir / "identification.json";
  if (!fs::exists(results, error) && !fs::exists(summary, error)) {
    if (fs::exists(manoeuvre, error)) {
      Json j = read_json(manoeuvre, "manoeuvre summary");
      if (!is_object_with(j, "manoeuvre") || !is_object_with(j, "indices"))
        throw ScenarioError(manoeuvre.string(), 0, 0, "",
                            "no manoeuvre and indices: not the manoeuvre.json of "
                            "trackline manoeuvre");
      return {ReportKind::manoeuvre, std::move(j)};
    }
    if (fs::exists(identification, error)) {
      Json j = read_json(identification, "identification");
      if (!is_object_with(j, "K") || !is_object_with(j, "T"))
        throw ScenarioError(identification.string(), 0, 0, "",
                            "no K and T: not the identification.json of "
                            "trackline identify");
      return {ReportKind::identify, std::move(j)};
    }
    if (fs::exists(dir / "model.yaml", error))
      throw InputError(dir.string() +
                       " has a model.yaml but no identification.json: written by a trackline "
                       "identify before the report read identify directories; run it again");
  }
  if (fs::exists(results, error) && !fs::exists(summary, error)) {
    Json j = read_json(results, "compare results");
    if (j.is_array())
      throw InputError(results.string() +
                       " is a list of records, as trackline reproduce writes; trackline report reads the "
                       "directories of run, compare and sweep");
    if (!is_object_with(j, "controllers") || !j.at("controllers").is_object())
      throw ScenarioError(results.string(), 0, 0, "controllers",
                          "missing or not an object: not the results.json of trackline compare");
    return {ReportKind::compare, std::move(j)};
  }
  if (!fs::exists(summary, error))
    throw InputError(dir.string() +
                     " is not a trackline output directory: it has none of summary.json (run, sweep), "
                     "results.json (compare), manoeuvre.json (manoeuvre) and identification.json (identify)");
  Json j = read_json(summary, "summary");
  if (is_object_with(j, "controllers") && j.at("controllers").is_object() && is_object_with(j, "spec_hash"))
    return {ReportKind::sweep, std::move(j)};
  if (is_object_with(j, "controller") && is_object_with(j, "status")) return {ReportKind::run, std::move(j)};
  throw ScenarioError(summary.string(), 0, 0, "",
                      "neither a run's summary (controller, status) nor a sweep's (spec_hash, controllers)");
}

/// Why DIR/`file` (its content `text`) is not shown, or empty if `manifest` vouches for it:
/// a trackline manifest that lists the file with its size and SHA-256.
std::string unverified(const std::optional<Json>& manifest, const std::string& file, const std::string& text) {
  if (!manifest) return "the directory has no manifest.json to show that trackline wrote it";
  const Json& m = *manifest;
  if (!m.is_object() || !m.contains("format") || m.at("format") != manifest_format)
    return "manifest.json is not a trackline manifest (format " + std::string(manifest_format) + ")";
  if (m.contains("files") && m.at("files").is_array())
    for (const Json& f : m.at("files"))
      if (f.is_object() && f.contains("path") && f.at("path") == file) {
        const bool same = f.contains("bytes") && f.at("bytes").is_number_unsigned() &&
                          f.at("bytes").get<std::uintmax_t>() == text.size() && f.contains("sha256") &&
                          f.at("sha256") == sha256_hex(text);
        return same ? std::string()
                    : "its size or SHA-256 is not the one manifest.json records: it changed since trackline wrote it";
      }
  return "manifest.json does not list it, so trackline did not write it";
}

/// The figures of the page: each DIR/<name>.svg that the manifest records with its SHA-256,
/// unless `no_figures`; a note in place of any other. A DIR/<name>.gp is never run: a script
/// in a directory someone sent is code, and gnuplot's system() would run it as the user.
std::vector<ReportFigure> read_figures(const fs::path& dir, const std::vector<std::string>& names,
                                       const std::optional<Json>& manifest, bool no_figures) {
  std::vector<ReportFigure> figures;
  for (const std::string& name : names) {
    ReportFigure figure{name, {}, {}};
    const fs::path svg = dir / (name + ".svg");
    std::error_code error;
    const bool has_svg = fs::exists(fs::symlink_status(svg, error));
    if (no_figures) {
      figure.note = "--no-figures was given";
    } else if (has_svg) {
      std::string text = detail::read_text_file(svg, "figure", kMaxSvg, detail::FileKinds::regular_only);
      if (const std::string why = unverified(manifest, name + ".svg", text); why.empty()) {
        figure.svg = std::move(text);
      } else {
        figure.note = name + ".svg is not shown: " + why;
      }
    } else if (fs::exists(fs::symlink_status(dir / (name + ".gp"), error))) {
      // (The message says why, so that no one renders a stranger's script to see the figure.)
      figure.note = name + ".svg is missing (written with --no-figures, or without gnuplot on PATH)";
      figure.note += "; trackline report does not run " + name + ".gp, a script that could run any command as you";
      figure.note += ": run the command again with gnuplot on PATH to have the figure";
    } else {
      figure.note = "the directory has neither " + name + ".svg nor " + name +
                    ".gp (written with --format mat, whose tables have no CSV for gnuplot to read?)";
    }
    figures.push_back(std::move(figure));
  }
  return figures;
}

/// The records of an RFC 4180 CSV text, at most `limit` of them; `count` gets them all.
std::vector<std::vector<std::string>> csv_records(const std::string& text, std::size_t limit, std::size_t& count) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string cell;
  bool quoted = false;
  count = 0;
  const auto end_record = [&] {
    record.push_back(std::move(cell));
    cell.clear();
    if (records.size() < limit) records.push_back(std::move(record));
    record.clear();
    ++count;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n') {
      end_record();
    } else if (c != '\r') {
      cell += c;
    }
  }
  if (!cell.empty() || !record.empty()) end_record();
  return records;
}

/// The resolved scenario that manifest.json's `scenario` key holds (app/provenance.cpp writes
/// it), read by the strict scenario reader from that text: data, bounded by the scenario
/// limit, and parse_scenario opens no file and runs nothing. Sets page.scenario, or
/// page.scenario_note saying why there is none.
void read_manifest_scenario(ReportPage& page, const std::optional<Json>& manifest, const fs::path& file) {
  if (!manifest) {
    page.scenario_note = "the directory has no manifest.json, which records the scenario";
    return;
  }
  if (page.kind == ReportKind::sweep) {
    page.scenario_note = "a sweep runs a scenario per case: its base file and spec are in manifest.json (spec)";
    return;
  }
  const Json& m = *manifest;
  if (!m.is_object() || !m.contains("scenario")) {
    page.scenario_note = "manifest.json has no scenario key";
    return;
  }
  if (!m.at("scenario").is_string()) {
    page.scenario_note = "manifest.json's scenario is not a string of YAML";
    return;
  }
  const std::string& text = m.at("scenario").get_ref<const std::string&>();
  if (text.size() > scenario_max_bytes) {
    page.scenario_note = "manifest.json's scenario is larger than a scenario file may be";
    return;
  }
  try {
    const LoadedScenario loaded = parse_scenario(text, file.string() + " (its scenario)", {}, page.scenario_use);
    page.scenario = loaded.scenario;
  } catch (const std::exception& e) {
    // A scenario this build refuses (malformed, or a newer trackline's keys): the rest of the
    // page is still written.
    page.scenario_note = std::string("manifest.json's scenario could not be read: ") + e.what();
  }
}

/// The label and unit of each index of a manoeuvre of type `name` (manoeuvre_rows and
/// heading_step_rows: the rows the terminal prints).
std::vector<ReportKeyLabel> manoeuvre_labels(const Json& summary, const std::optional<Scenario>& scenario) {
  std::vector<ReportKeyLabel> out;
  const Json& name = summary.at("manoeuvre");
  ManoeuvreResult result;
  for (const ManoeuvreType type : {ManoeuvreType::turning_circle, ManoeuvreType::zigzag, ManoeuvreType::heading_steps})
    if (name.is_string() && to_string(type) == name.get<std::string>()) result.params.type = type;
  for (const ManoeuvreRow& row : manoeuvre_rows(result)) out.push_back({row.key, row.label, row.unit});
  const YawInput input = scenario ? scenario->vessel.yaw_input() : registered_yaw_inputs()[0];
  for (const ManoeuvreRow& row : heading_step_rows(HeadingStepIndices{}, input))
    out.push_back({row.key, row.label, row.unit});
  return out;
}

/// The figures a manoeuvre directory has, by its trial (app/manoeuvre.cpp's trial_figures).
std::vector<std::string> manoeuvre_figures(const Json& summary) {
  const Json& name = summary.at("manoeuvre");
  const std::string trial = name.is_string() ? name.get<std::string>() : std::string();
  if (trial == to_string(ManoeuvreType::turning_circle)) return {"track", "signals"};
  if (trial == to_string(ManoeuvreType::zigzag)) return {"zigzag"};
  if (trial == to_string(ManoeuvreType::heading_steps)) return {"heading"};
  return {};
}

}  // namespace

WrittenReport write_report(const fs::path& dir, bool no_figures, const fs::path& out) {
  auto [kind, data] = read_summary(dir);
  // Not while a run writes into DIR (nor two reports at once): its files would not match.
  claim_output_directory(dir);
  ReportPage page;
  page.kind = kind;
  page.directory = dir.string();
  std::vector<std::string> names{"route", "signals"};
  if (kind == ReportKind::sweep) {
    names = {"itae"};
    std::error_code error;
    if (fs::exists(fs::symlink_status(dir / "cases.csv", error))) {
      // The header and the first 20 cases.
      page.cases = csv_records(
          detail::read_text_file(dir / "cases.csv", "sweep cases", kMaxCasesCsv, detail::FileKinds::regular_only), 21,
          page.case_rows);
      if (page.case_rows > 0) --page.case_rows;
    }
  }
  page.data = std::move(data);
  std::optional<Json> manifest;
  std::error_code error;
  if (fs::exists(fs::symlink_status(dir / "manifest.json", error))) {
    // Checked by the strict reader before html_report parses and pretty-prints it: a
    // manifest nested 50,000 deep would overflow the stack of nlohmann's recursive dump.
    const fs::path file = dir / "manifest.json";
    page.manifest = detail::read_text_file(file, "manifest", detail::manifest_json_limits.max_bytes,
                                           detail::FileKinds::regular_only);
    manifest = detail::parse_json_text(*page.manifest, file.string(), detail::manifest_json_limits);
  }
  page.scenario_use = kind == ReportKind::manoeuvre || kind == ReportKind::identify ? ScenarioUse::vessel_only
                                                                                    : ScenarioUse::closed_loop;
  read_manifest_scenario(page, manifest, dir / "manifest.json");
  if (kind == ReportKind::manoeuvre) {
    names = manoeuvre_figures(page.data);
    page.key_labels = manoeuvre_labels(page.data, page.scenario);
  }
  if (kind == ReportKind::identify) names.clear();  // identify draws no figure
  page.figures = read_figures(dir, names, manifest, no_figures);

  WrittenReport written{out.empty() ? dir / "report.html" : out, {}, page.manifest.has_value()};
  OutputBatch batch;
  batch.write(written.file, html_report(page));
  batch.commit();
  written.figures = std::move(page.figures);
  return written;
}

}  // namespace trackline::io
