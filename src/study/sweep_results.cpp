// Sweep results (docs/sweep.md): cases.csv, rows.json written and read back, summary.json, shard.json,
// merging shards, and writing one result directory as a batch.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "trackline/core/error.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/manifest.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/study/statistics.hpp"
#include "trackline/study/sweep.hpp"
#include "trackline/output/manifest.hpp"

namespace trackline::io {
namespace {

constexpr std::string_view kShardFormat = "trackline-sweep-shard/1";
constexpr std::array kStatuses{CaseStatus::converged, CaseStatus::not_converged, CaseStatus::limit_cycle,
                               CaseStatus::non_finite, CaseStatus::invalid};

/// One text cell of cases.csv (csv.hpp's one writer of text cells).
void append_cell(std::string& out, std::string_view cell) { append_csv_cell(out, cell); }

/// The metric `name` of the non-failed rows of `controller` whose value is finite.
std::vector<double> metric_values(const std::vector<CaseRow>& rows, ControllerType controller, std::size_t metric) {
  std::vector<double> values;
  for (const CaseRow& row : rows)
    if (row.controller == controller && !failed(row.status) && std::isfinite(row.metrics[metric]))
      values.push_back(row.metrics[metric]);
  return values;
}

Json statistics_json(const Statistics& s) {
  Json j;
  j["count"] = s.count;
  j["mean"] = s.mean;
  j["std"] = s.standard_deviation;
  j["min"] = s.min;
  j["max"] = s.max;
  static constexpr std::array<const char*, 5> names{"q05", "q25", "q50", "q75", "q95"};
  static_assert(names.size() == summary_probabilities.size());
  for (std::size_t k = 0; k < names.size(); ++k) j[names[k]] = s.quantiles[k];
  return j;
}

std::string controller_list(const std::vector<ControllerType>& controllers) {
  std::string out;
  for (ControllerType c : controllers) out += (out.empty() ? "" : ", ") + std::string(to_string(c));
  return out;
}

std::string shard_text(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

}  // namespace

std::vector<std::string> sweep_columns(const std::vector<std::string>& parameters, const YawInput& input) {
  std::vector<std::string> columns{"case", "controller"};
  columns.insert(columns.end(), parameters.begin(), parameters.end());
  columns.emplace_back("status");
  for (std::string_view m : sweep_metric_names) columns.push_back(input.key(m));
  columns.emplace_back("steps");
  columns.emplace_back("reason");
  return columns;
}

std::string cases_csv(const std::vector<std::string>& parameters, const std::vector<CaseRow>& rows,
                      const YawInput& input) {
  std::string out;
  const std::vector<std::string> columns = sweep_columns(parameters, input);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    append_cell(out, columns[i]);
  }
  out += '\n';
  for (const CaseRow& row : rows) {
    out += std::to_string(row.case_index);
    out += ',';
    out += to_string(row.controller);
    for (const std::string& v : row.values) {
      out += ',';
      append_cell(out, v);
    }
    out += ',';
    out += to_string(row.status);
    const bool ran = row.status != CaseStatus::invalid;
    for (double m : row.metrics) {
      out += ',';
      if (ran) out += format_number(m);
    }
    out += ',';
    if (ran) out += std::to_string(row.steps);
    out += ',';
    append_cell(out, row.reason);
    out += '\n';
  }
  return out;
}

MatValue cases_mat(const std::vector<std::string>& parameters, const std::vector<CaseRow>& rows,
                   const YawInput& input) {
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  const auto numbers = [&](auto value) {
    std::vector<double> column;
    column.reserve(rows.size());
    for (const CaseRow& row : rows) column.push_back(value(row));
    return MatValue::column(std::move(column));
  };
  const auto texts = [&](auto value) {
    std::vector<std::string> column;
    column.reserve(rows.size());
    for (const CaseRow& row : rows) column.emplace_back(value(row));
    return MatValue::strings(std::move(column));
  };
  std::vector<MatField> fields;
  fields.push_back({"case", numbers([](const CaseRow& r) { return static_cast<double>(r.case_index); })});
  fields.push_back({"controller", texts([](const CaseRow& r) { return std::string(to_string(r.controller)); })});
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    // A number when the whole cell reads as one, as a MATLAB user would want to plot it.
    std::vector<double> parsed;
    for (const CaseRow& row : rows) {
      const std::string& cell = row.values.at(p);
      double v = 0.0;
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) break;
      parsed.push_back(v);
    }
    if (parsed.size() == rows.size())
      fields.push_back({parameters[p], MatValue::column(std::move(parsed))});
    else
      fields.push_back({parameters[p], texts([p](const CaseRow& r) { return r.values.at(p); })});
  }
  fields.push_back({"status", texts([](const CaseRow& r) { return std::string(to_string(r.status)); })});
  for (std::size_t m = 0; m < sweep_metric_names.size(); ++m)
    fields.push_back({input.key(sweep_metric_names[m]), numbers([m, none](const CaseRow& r) {
                        return r.status == CaseStatus::invalid ? none : r.metrics[m];
                      })});
  fields.push_back({"steps", numbers([none](const CaseRow& r) {
                      return r.status == CaseStatus::invalid ? none : static_cast<double>(r.steps);
                    })});
  fields.push_back({"reason", texts([](const CaseRow& r) { return r.reason; })});
  return MatValue::record(std::move(fields));
}

namespace {

constexpr std::string_view kRowsFormat = "trackline-sweep-rows/1";

/// A metric in rows.json: JSON has no NaN or infinity, so NaN is null and the infinities
/// are the strings "inf" and "-inf"; finite doubles are written in a form that reads back
/// to the same bits.
Json metric_json(double value) {
  if (std::isnan(value)) return nullptr;
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

}  // namespace

Json rows_json(const SweepInfo& info, const std::vector<CaseRow>& rows) {
  Json list = Json::array();
  for (const CaseRow& row : rows) {
    Json r;
    r["case"] = row.case_index;
    r["controller"] = std::string(to_string(row.controller));
    Json values = Json::object();
    for (std::size_t k = 0; k < info.parameters.size() && k < row.values.size(); ++k)
      values[info.parameters[k]] = row.values[k];
    r["values"] = std::move(values);
    r["status"] = std::string(to_string(row.status));
    Json metrics = Json::object();
    for (std::size_t m = 0; m < sweep_metric_names.size(); ++m)
      metrics[info.yaw_input.key(sweep_metric_names[m])] = metric_json(row.metrics[m]);
    r["metrics"] = std::move(metrics);
    r["steps"] = row.steps;
    r["reason"] = row.reason;
    if (!row.warnings.empty()) r["warnings"] = row.warnings;  // absent when none: older rows stay byte for byte
    list.push_back(std::move(r));
  }
  Json j;
  j["format"] = std::string(kRowsFormat);
  j["spec_hash"] = info.spec_hash;
  j["rows"] = std::move(list);
  return j;
}

std::vector<CaseRow> parse_rows_json(std::string_view text, const std::string& file, const SweepInfo& info) {
  const auto bad = [&](const std::string& key, const std::string& problem) {
    return ScenarioError(file, 0, 0, key, problem);
  };
  /// The members of object `o` at `path`, which must be exactly `keys`, in any order.
  const auto members = [&](const Json& o, const std::string& path, const std::vector<std::string>& keys) {
    if (!o.is_object()) throw bad(path, "expected a JSON object");
    for (const auto& [key, value] : o.items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        throw bad(path.empty() ? key : path + "." + key, "unknown key");
    for (const std::string& key : keys)
      if (!o.contains(key)) throw bad(path.empty() ? key : path + "." + key, "missing");
  };
  std::vector<std::string> metric_keys;
  for (std::string_view m : sweep_metric_names) metric_keys.push_back(info.yaw_input.key(m));
  // The rows of shard.json bound the list before it is read: each row is checked and kept
  // as it is parsed (the JSON reader's row sink), never as one DOM of the whole file.
  const std::size_t max_rows = info.cases * std::max<std::size_t>(info.controllers.size(), 1);
  std::vector<CaseRow> rows;
  const auto convert = [&](std::size_t r, const Json& item) {
    const std::string at = "rows[" + std::to_string(r) + "]";
    if (r >= max_rows)
      throw bad(at, "more rows than the " + std::to_string(info.cases) + " cases x " +
                        std::to_string(info.controllers.size()) + " controllers of its shard.json");
    std::vector<std::string> row_warnings;
    if (item.is_object() && item.contains("warnings")) {
      const Json& warnings = item["warnings"];
      if (!warnings.is_array() || warnings.empty()) throw bad(at + ".warnings", "expected a non-empty list of key paths");
      for (const Json& w : warnings) {
        if (!w.is_string()) throw bad(at + ".warnings", "expected a list of key paths");
        row_warnings.push_back(w.get<std::string>());
      }
      members(item, at, {"case", "controller", "values", "status", "metrics", "steps", "reason", "warnings"});
    } else {
      members(item, at, {"case", "controller", "values", "status", "metrics", "steps", "reason"});
    }
    CaseRow row;
    if (!item["case"].is_number_unsigned()) throw bad(at + ".case", "expected a whole number >= 0");
    row.case_index = item["case"].get<std::size_t>();
    const Json& controller = item["controller"];
    const std::optional<ControllerType> type =
        controller.is_string() ? parse_controller_type(controller.get<std::string>()) : std::nullopt;
    if (!type) throw bad(at + ".controller", controller.dump() + " is not a controller");
    row.controller = *type;
    members(item["values"], at + ".values", info.parameters);
    for (const std::string& p : info.parameters) {
      const Json& v = item["values"][p];
      if (!v.is_string()) throw bad(at + ".values." + p, "expected the cases.csv cell as a string");
      row.values.push_back(v.get<std::string>());
    }
    const Json& status = item["status"];
    const auto known = std::find_if(kStatuses.begin(), kStatuses.end(), [&](CaseStatus s) {
      return status.is_string() && to_string(s) == status.get<std::string>();
    });
    if (known == kStatuses.end()) throw bad(at + ".status", status.dump() + " is not a status");
    row.status = *known;
    members(item["metrics"], at + ".metrics", metric_keys);
    for (std::size_t m = 0; m < sweep_metric_names.size(); ++m) {
      const Json& v = item["metrics"][metric_keys[m]];
      if (v.is_number()) {
        row.metrics[m] = v.get<double>();
      } else if (v.is_null()) {
        row.metrics[m] = std::numeric_limits<double>::quiet_NaN();
      } else if (v == "inf" || v == "-inf") {
        row.metrics[m] =
            v == "inf" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      } else {
        throw bad(at + ".metrics." + metric_keys[m], "expected a number, null, \"inf\" or \"-inf\", got " + v.dump());
      }
    }
    if (!item["steps"].is_number_integer()) throw bad(at + ".steps", "expected a whole number");
    row.steps = item["steps"].get<std::int64_t>();
    if (!item["reason"].is_string()) throw bad(at + ".reason", "expected a string");
    row.reason = item["reason"].get<std::string>();
    row.warnings = std::move(row_warnings);
    if (failed(row.status) == row.reason.empty())
      throw bad(at + ".reason",
                failed(row.status) ? "a failed case needs its reason" : "only a failed case has a reason");
    rows.push_back(std::move(row));
  };
  const Json j = detail::parse_json_text(text, file, detail::rows_json_limits, convert);
  if (!j.is_object()) throw bad("", "expected a JSON object");
  // The rows were taken out as they were read: "rows" is left as an empty list.
  members(j, "", {"format", "spec_hash", "rows"});
  if (j["format"] != std::string(kRowsFormat)) throw bad("format", "expected '" + std::string(kRowsFormat) + "'");
  if (j["spec_hash"] != info.spec_hash)
    throw bad("spec_hash", "expected " + info.spec_hash + ", the spec_hash of its shard.json");
  if (!j["rows"].is_array()) throw bad("rows", "expected a list");
  return rows;
}

Json sweep_summary(const SweepInfo& info, const std::vector<CaseRow>& rows) {
  Json j;
  j["spec_hash"] = info.spec_hash;
  j["cases"] = info.controllers.empty() ? 0 : rows.size() / info.controllers.size();
  // The spec's `metric`: the index its figure and printed table show (docs/sweep.md).
  j["primary_metric"] = info.yaw_input.key(metric_fields[info.metric].key);
  j["statistics"] =
      "over the rows that did not fail (status converged, not_converged or limit_cycle) and whose value is finite; std "
      "is the "
      "sample standard deviation (n - 1); quantiles q05..q95 by linear interpolation between order statistics "
      "(Hyndman & Fan type 7, the default of R and NumPy)";
  Json controllers = Json::object();
  for (ControllerType controller : info.controllers) {
    Json c;
    Json status = Json::object();
    std::size_t runs = 0, failures = 0;
    for (CaseStatus s : kStatuses) {
      const auto n = static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [&](const CaseRow& row) {
        return row.controller == controller && row.status == s;
      }));
      status[std::string(to_string(s))] = n;
      runs += n;
      if (failed(s)) failures += n;
    }
    c["runs"] = runs;
    c["failed"] = failures;
    c["status"] = std::move(status);
    Json metrics = Json::object();
    for (std::size_t m = 0; m < sweep_metric_names.size(); ++m)
      metrics[info.yaw_input.key(sweep_metric_names[m])] =
          statistics_json(describe(metric_values(rows, controller, m)));
    c["metrics"] = std::move(metrics);
    controllers[std::string(to_string(controller))] = std::move(c);
  }
  j["controllers"] = std::move(controllers);
  // The scenario warnings the cases' values brought, once per key path: how many runs had
  // it and which cases (absent when none, so that a summary without warnings is unchanged).
  std::map<std::string, std::pair<std::size_t, std::vector<std::size_t>>> warned;
  for (const CaseRow& row : rows)
    for (const std::string& key : row.warnings) {
      auto& [runs, cases] = warned[key];
      ++runs;
      if (cases.empty() || cases.back() != row.case_index) cases.push_back(row.case_index);
    }
  if (!warned.empty()) {
    Json warnings = Json::object();
    for (auto& [key, counts] : warned) warnings[key] = {{"runs", counts.first}, {"cases", std::move(counts.second)}};
    j["warnings"] = std::move(warnings);
  }
  return j;
}

Json shard_json(const SweepInfo& info, std::size_t rows) {
  Json j;
  j["format"] = std::string(kShardFormat);
  j["spec_hash"] = info.spec_hash;
  j["trackline_version"] = info.version;
  j["cases"] = info.cases;
  Json controllers = Json::array();
  for (ControllerType c : info.controllers) controllers.push_back(std::string(to_string(c)));
  j["controllers"] = std::move(controllers);
  j["parameters"] = info.parameters;
  j["shard"] = info.shard.index;
  j["shards"] = info.shard.count;
  j["rows"] = rows;
  if (info.yaw_input != rudder_angle_input) j["yaw_input"] = std::string(info.yaw_input.stem);
  // The primary index when it is not the paper's ITAE, so that other sweeps' files are as they were.
  if (info.metric != 0) j["metric"] = std::string(metric_fields[info.metric].key);
  return j;
}

std::pair<SweepInfo, std::size_t> parse_shard_json(std::string_view text, const std::string& file) {
  const Json j = detail::parse_json_text(text, file, detail::shard_json_limits);
  const auto bad = [&](const std::string& key, const std::string& problem) -> ScenarioError {
    return ScenarioError(file, 0, 0, key, problem);
  };
  if (!j.is_object()) throw bad("", "expected a JSON object");
  static constexpr std::array<std::string_view, 11> keys{
      "format", "spec_hash", "trackline_version", "cases", "controllers", "parameters", "shard",
      "shards", "rows",      "yaw_input",         "metric"};
  for (const auto& [key, value] : j.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) throw bad(key, "unknown key");
  const auto get = [&](std::string_view key) -> const Json& {
    const auto it = j.find(key);
    if (it == j.end()) throw bad(std::string(key), "missing");
    return *it;
  };
  const auto string = [&](std::string_view key) {
    const Json& v = get(key);
    if (!v.is_string()) throw bad(std::string(key), "expected a string");
    return v.get<std::string>();
  };
  // Every count is bounded before anything is sized by it: a sweep has at most
  // max_sweep_cases cases, a shard count at most one shard a case.
  const auto count = [&](std::string_view key, std::size_t max) {
    const Json& v = get(key);
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > max)
      throw bad(std::string(key), "expected a whole number from 0 to " + std::to_string(max) + ", got " + v.dump());
    return v.get<std::size_t>();
  };
  if (string("format") != kShardFormat) throw bad("format", "expected '" + std::string(kShardFormat) + "'");
  SweepInfo info;
  info.spec_hash = string("spec_hash");
  info.version = string("trackline_version");
  info.cases = count("cases", max_sweep_cases);
  const Json& controllers = get("controllers");
  if (!controllers.is_array()) throw bad("controllers", "expected a list");
  for (const Json& c : controllers) {
    const std::optional<ControllerType> type =
        c.is_string() ? parse_controller_type(c.get<std::string>()) : std::nullopt;
    if (!type) throw bad("controllers", "expected controller names, got " + c.dump());
    if (std::find(info.controllers.begin(), info.controllers.end(), *type) != info.controllers.end())
      throw bad("controllers", c.dump() + " is given twice");
    info.controllers.push_back(*type);
  }
  const Json& parameters = get("parameters");
  if (!parameters.is_array()) throw bad("parameters", "expected a list");
  for (const Json& p : parameters) {
    if (!p.is_string()) throw bad("parameters", "expected key paths, got " + p.dump());
    info.parameters.push_back(p.get<std::string>());
  }
  // The metrics' names: the rudder's unless shard.json names another input (SweepInfo).
  if (j.contains("yaw_input")) {
    const std::string stem = string("yaw_input");
    if (stem == yaw_moment_input.stem)
      info.yaw_input = yaw_moment_input;
    else if (stem != rudder_angle_input.stem)
      throw bad("yaw_input",
                "expected '" + std::string(yaw_moment_input.stem) + "' (or none: the rudder), got '" + stem + "'");
  }
  if (j.contains("metric")) {
    const std::string key = string("metric");
    const auto it =
        std::find_if(metric_fields.begin(), metric_fields.end(), [&](const MetricField& f) { return f.key == key; });
    if (it == metric_fields.end()) throw bad("metric", "expected a metric key (metric_fields), got '" + key + "'");
    info.metric = static_cast<std::size_t>(it - metric_fields.begin());
  }
  info.shard = Shard{count("shard", max_sweep_cases), count("shards", std::max<std::size_t>(info.cases, 1))};
  if (info.shard.count == 0 || info.shard.index >= info.shard.count)
    throw bad("shard", shard_text(info.shard) + " is not K/N with 0 <= K < N");
  // The limits the sweep itself has (sweep.hpp): merge allocates per run. (`shards` <= `cases`
  // <= max_sweep_cases = max_sweep_shards already.)
  std::size_t runs = 0;
  if (info.cases > max_sweep_cases || __builtin_mul_overflow(info.cases, info.controllers.size(), &runs) ||
      runs > max_sweep_runs(info.parameters.size()))
    throw bad("cases", std::to_string(info.cases) + " cases x " + std::to_string(info.controllers.size()) +
                           " controllers exceed the limit of " +
                           std::to_string(max_sweep_runs(info.parameters.size())) + " runs for a sweep of " +
                           std::to_string(info.parameters.size()) + (info.parameters.size() == 1 ? " key" : " keys"));
  return {info, count("rows", runs)};
}

SweepPart read_sweep_part(const std::filesystem::path& directory) {
  const std::filesystem::path shard_file = directory / "shard.json";
  const std::filesystem::path rows_file = directory / "rows.json";
  auto [info, rows] = parse_shard_json(
      detail::read_text_file(shard_file, "shard.json", detail::shard_json_limits.max_bytes), shard_file.string());
  const std::string file = rows_file.string();
  SweepPart part{directory.string(), info,
                 parse_rows_json(detail::read_text_file(rows_file, "rows.json", detail::rows_json_limits.max_bytes),
                                 file, info)};
  if (part.rows.size() != rows)
    throw ScenarioError(
        file, 0, 0, "",
        std::to_string(part.rows.size()) + " rows, but " + shard_file.string() + " says " + std::to_string(rows));
  for (std::size_t r = 0; r < part.rows.size(); ++r) {
    const CaseRow& row = part.rows[r];
    const std::string at = "rows[" + std::to_string(r) + "]";
    if (row.case_index >= info.cases || !info.shard.contains(row.case_index))
      throw ScenarioError(file, 0, 0, at + ".case",
                          std::to_string(row.case_index) + " is not a case of shard " + shard_text(info.shard) +
                              " of " + std::to_string(info.cases) + " cases");
    if (std::find(info.controllers.begin(), info.controllers.end(), row.controller) == info.controllers.end())
      throw ScenarioError(
          file, 0, 0, at + ".controller",
          std::string(to_string(row.controller)) + " is not one of " + controller_list(info.controllers));
  }
  return part;
}

SweepPart merge_sweep_parts(const std::vector<SweepPart>& parts) {
  if (parts.empty()) throw std::invalid_argument("merge_sweep_parts: no parts");
  const SweepPart& first = parts.front();
  // Problems of the set as a whole are the merge's, so they name it as the place.
  const auto fail = [](const std::string& problem) { return ScenarioError("merge", 0, 0, "", problem); };
  for (const SweepPart& p : parts) {
    if (p.info.spec_hash != first.info.spec_hash)
      throw fail(p.directory + " belongs to another sweep: spec_hash " + p.info.spec_hash + ", but " +
                 first.info.spec_hash + " in " + first.directory);
    if (p.info.version != first.info.version)
      throw fail(p.directory + " was computed by trackline " + p.info.version + " but " + first.directory + " by " +
                 first.info.version + ": results may differ between versions");
    if (p.info.cases != first.info.cases || p.info.controllers != first.info.controllers ||
        p.info.parameters != first.info.parameters)
      throw fail(p.directory + " and " + first.directory + " describe different cases, controllers or parameters");
    if (p.info.shard.count != first.info.shard.count)
      throw fail(p.directory + " is shard " + shard_text(p.info.shard) + " but " + first.directory + " is shard " +
                 shard_text(first.info.shard) + ": the shard counts differ");
  }
  const std::size_t count = first.info.shard.count;
  std::vector<const SweepPart*> by_index(count, nullptr);
  for (const SweepPart& p : parts) {
    const SweepPart*& slot = by_index[p.info.shard.index];
    if (slot) throw fail(slot->directory + " and " + p.directory + " are both shard " + shard_text(p.info.shard));
    slot = &p;
  }
  std::string missing;
  std::size_t missing_count = 0;
  for (std::size_t k = 0; k < count; ++k)
    if (!by_index[k]) {
      missing += (missing.empty() ? "" : ", ") + shard_text(Shard{k, count});
      ++missing_count;
    }
  if (!missing.empty())
    throw fail((missing_count == 1 ? "shard " + missing + " is" : "shards " + missing + " are") +
               " missing: every case must be given exactly once");

  // Every shard is there once; each row must still be there exactly once (shard.json and
  // cases.csv can be edited apart).
  const std::vector<ControllerType>& controllers = first.info.controllers;
  const std::size_t per_case = controllers.size();
  // Too few rows is found from the rows themselves, before anything is sized by shard.json's
  // `cases` (up to max_sweep_cases): the slots below are never more than the rows given.
  std::size_t given = 0;
  for (const SweepPart& p : parts) given += p.rows.size();
  if (given < first.info.cases * per_case) {
    std::vector<std::size_t> present;
    present.reserve(given);
    for (const SweepPart& p : parts)
      for (const CaseRow& row : p.rows)
        present.push_back(row.case_index * per_case +
                          static_cast<std::size_t>(std::find(controllers.begin(), controllers.end(), row.controller) -
                                                   controllers.begin()));
    std::sort(present.begin(), present.end());
    present.erase(std::unique(present.begin(), present.end()), present.end());
    std::size_t i = 0;
    while (i < present.size() && present[i] == i) ++i;
    throw fail(by_index[(i / per_case) % count]->directory + " lacks case " + std::to_string(i / per_case) + " with " +
               std::string(to_string(controllers[i % per_case])));
  }
  std::vector<std::optional<CaseRow>> slots(first.info.cases * per_case);
  std::vector<const std::string*> source(slots.size(), nullptr);
  for (const SweepPart& p : parts)
    for (const CaseRow& row : p.rows) {
      const auto c = static_cast<std::size_t>(std::find(controllers.begin(), controllers.end(), row.controller) -
                                              controllers.begin());
      // Guarded here too (read_sweep_part checks the files): the index must not spill into
      // another case's slot or past the end.
      if (row.case_index >= first.info.cases || c == per_case)
        throw fail(p.directory + " has case " + std::to_string(row.case_index) + " with " +
                   std::string(to_string(row.controller)) + ", which is not in the sweep of " +
                   std::to_string(first.info.cases) + " cases");
      const std::size_t i = row.case_index * per_case + c;
      if (slots[i])
        throw fail("case " + std::to_string(row.case_index) + " with " + std::string(to_string(row.controller)) +
                   " is given twice, in " + *source[i] + " and " + p.directory);
      slots[i] = row;
      source[i] = &p.directory;
    }
  SweepPart merged{"merged", first.info, {}};
  merged.info.shard = Shard{};
  merged.rows.reserve(slots.size());
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i])
      throw fail(by_index[(i / per_case) % count]->directory + " lacks case " + std::to_string(i / per_case) +
                 " with " + std::string(to_string(controllers[i % per_case])));
    merged.rows.push_back(std::move(*slots[i]));
  }
  return merged;
}

namespace {

/// The stem of the distribution figure's files: "itae" for the paper's ITAE of w_e (the
/// default), else the primary index's key (iae_y.gp, ...).
std::string figure_stem(const SweepInfo& info) {
  return info.metric == 0 ? std::string("itae") : info.yaw_input.key(metric_fields[info.metric].key);
}

/// Adds the distribution figure of the primary index (the spec's `metric`, the ITAE of w_e by
/// default) to `batch`: DIR/STEM.gp and, with `gnuplot`, DIR/STEM.png and DIR/STEM.svg drawn
/// from the temporary of DIR/cases.csv (already written).
void add_itae_figure(OutputBatch& batch, const std::filesystem::path& dir, const SweepInfo& info,
                     const std::vector<CaseRow>& rows, const std::optional<std::filesystem::path>& gnuplot,
                     double figure_timeout_s, SweepOutputs& out) {
  const std::filesystem::path cases = dir / "cases.csv";
  // Per controller; logarithmic when every value drawn is > 0 and they span a decade or more
  // (ITAE differs by orders of magnitude between TLC and FDO-TLC, paper Table 2), linear when
  // the spread is narrower and a log axis would show no tic.
  const std::size_t metric = info.metric;
  const MetricName named = metric_name(metric_fields[metric], info.yaw_input);
  const std::string stem = figure_stem(info);
  DistributionFigure figure{
      stem,
      named.label + " per controller" +
          (info.shard.count > 1 ? " (shard " + shard_text(info.shard) + ")" : std::string()),
      named.label + " [" + named.unit + "]",
      cases,
      "controller",
      named.key,
      "status",
      {std::string(to_string(CaseStatus::converged)), std::string(to_string(CaseStatus::not_converged)),
       std::string(to_string(CaseStatus::limit_cycle))},
      {},
      false};
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (ControllerType c : info.controllers) {
    const Statistics s = describe(metric_values(rows, c, metric));
    figure.boxes.push_back({std::string(display_name(c)) + " (n = " + std::to_string(s.count) + ")",
                            std::string(to_string(c)), s.quantiles});
    if (s.count == 0) continue;
    low = std::min(low, s.min);
    high = std::max(high, s.max);
  }
  figure.log_scale = low > 0.0 && high >= 10.0 * low;
  out.script = dir / (stem + ".gp");
  batch.write(out.script, gnuplot_distribution_script(figure, dir));
  if (gnuplot) {
    // Point gnuplot at the temporaries: nothing is under its final name yet.
    GnuplotJob job{
        temporary_path(out.script), out.script.string(), {{curve_variable(0), temporary_path(cases).string()}}};
    job.variables.emplace_back("png", batch.reserve(dir / (stem + ".png")).string());
    job.variables.emplace_back("svg", batch.reserve(dir / (stem + ".svg")).string());
    // A failed figure costs only itself (the CLI reports it): the data are committed without it.
    out.figure_failure = run_gnuplot(*gnuplot, {job}, figure_timeout_s).front();
    if (out.figure_failure.empty()) {
      out.figure_rendered = true;
    } else {
      batch.forget(dir / (stem + ".png"));
      batch.forget(dir / (stem + ".svg"));
    }
  }
}

}  // namespace

SweepOutputs write_sweep_outputs(const std::filesystem::path& dir, const SweepInfo& info,
                                 const std::vector<CaseRow>& rows,
                                 const std::optional<std::filesystem::path>& gnuplot, std::optional<Json> manifest,
                                 DataFormats formats, double figure_timeout_s) {
  ensure_directory(dir);
  const std::filesystem::path cases = dir / "cases.csv";
  OutputBatch batch;
  if (formats.csv) batch.write(cases, cases_csv(info.parameters, rows, info.yaw_input));
  SweepOutputs out;
  out.summary = sweep_summary(info, rows);
  batch.write(dir / "rows.json", json_text(rows_json(info, rows)));
  batch.write(dir / "summary.json", json_text(out.summary));
  batch.write(dir / "shard.json", json_text(shard_json(info, rows.size())));
  if (formats.mat)
    add_mat_file(
        batch, dir / "cases.mat",
        {{"cases", cases_mat(info.parameters, rows, info.yaw_input)}, {"summary", mat_from_json(out.summary)}});
  // The figure's script reads cases.csv: none without it.
  if (formats.csv) add_itae_figure(batch, dir, info, rows, gnuplot, figure_timeout_s, out);
  if (manifest) add_manifest(batch, dir, std::move(*manifest));
  out.files = batch.commit();
  return out;
}

}  // namespace trackline::io
