// Sweep specs (docs/sweep.md): strict parsing, checking every key path against the base
// scenario, and expanding the spec into cases.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/study/sweep.hpp"

namespace trackline::io {
namespace {

using detail::Origin;
using detail::YamlEntry;
using detail::YamlReader;

[[noreturn]] void fail(const Origin& at, const std::string& path, const std::string& problem) {
  YamlReader::fail(at, path, problem);
}

/// `node` as flow YAML that reads back to the same nodes, with the same quoting: yaml-cpp's
/// emitter drops the quotes of "0.7", which would turn a quoted string into a number and
/// hide the mistake the scenario parser reports. A plain scalar is written as it was, or
/// quoted if it holds a flow indicator (then it cannot be a number anyway).
std::string flow_yaml(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      std::string out = "{";
      for (const auto& item : node)
        out += (out.size() > 1 ? ", " : "") + flow_yaml(item.first) + ": " + flow_yaml(item.second);
      return out + "}";
    }
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (const auto& item : node) out += (out.size() > 1 ? ", " : "") + flow_yaml(item);
      return out + "]";
    }
    case YAML::NodeType::Scalar: {
      const std::string& text = node.Scalar();
      const std::string& tag = node.Tag();
      const bool plain_safe = !text.empty() && text.find_first_of(",[]{}#:\"'\n") == std::string::npos &&
                              text.front() != ' ' && text.back() != ' ';
      if (tag == "!" || !plain_safe) return yaml_scalar(text);
      if (tag != "?") return "!<" + tag + "> " + text;
      return text;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "~";
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo): small, fixed, the same on every platform.
std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string hex16(std::uint64_t value) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4) out[static_cast<std::size_t>(i)] = digits[value & 0xf];
  return out;
}

/// The base scenario after `set`, and where each `set` entry is in the spec.
struct Base {
  std::string file;
  std::string text;
  std::vector<std::string> overrides;  ///< `set`
  std::vector<Origin> marks;           ///< where each override is in the spec
  ScenarioTemplate scenario;           ///< read once, with `set`
  std::optional<LoadedScenario> loaded;  ///< resolved and validated: the base values of the varied keys
};

/// Reads the base scenario with `set` into base.scenario and resolves it. A problem with
/// one of the `set` entries is reported at its place in the spec, as `set.key.path`.
void read_base(Base& base) {
  try {
    base.scenario = ScenarioTemplate(base.text, base.file, base.overrides);
    base.loaded.emplace(base.scenario.resolve());
  } catch (const ScenarioError& e) {
    for (std::size_t i = 0; i < base.overrides.size(); ++i)
      if (e.file() == "--set " + base.overrides[i])
        fail(base.marks[i], "set" + (e.key_path().empty() ? "" : "." + e.key_path()), e.problem());
    throw;
  }
}

/// The key of the base scenario at `path`, given at `mark` under `prefix` of the spec; the
/// scenario's messages (unknown key with "did you mean", index out of range, a section or a
/// list named) are reported there, as `prefix.key.path`.
ScenarioTemplate::Key check_key_path(const Base& base, const std::string& prefix, const std::string& path,
                                     const Origin& mark) {
  if (path == "controller.type")
    fail(mark, prefix + "." + path, "the controllers are given by 'controllers', not varied as a key");
  try {
    return base.scenario.key(path);
  } catch (const ScenarioError& e) {
    fail(mark, prefix + (e.key_path().empty() ? "" : "." + e.key_path()), e.problem());
  }
}

/// `e`'s key path under `section` in its one spelling (canonical_key_path); a malformed one
/// is reported at its place in the spec.
std::string canonical_in(const YamlEntry& e, const std::string& section) {
  try {
    return canonical_key_path(e.key);
  } catch (const ScenarioError& error) {
    fail(e.origin, section + "." + e.key, error.problem());
  }
}

/// A key the spec names: its spelling there, its section and its place.
struct KeyClaim {
  std::string spelling;
  std::string section;
  Origin origin;
};
/// The spec's keys by their one spelling.
using KeyClaims = std::map<std::string, KeyClaim, std::less<>>;

/// `key` (spelt `spelling` in `section` at `at`) as a key of the spec: refused if the spec
/// already names it (in any spelling) or a key within it, which this one, applied later,
/// would silently replace.
void claim(KeyClaims& claims, const std::string& key, const std::string& spelling, const std::string& section,
           const Origin& at) {
  const std::string where = section + "." + key;
  const auto named = [](const KeyClaim& c) {
    return c.section + "." + c.spelling + " (line " + std::to_string(c.origin.line) + ")";
  };
  if (const auto same = claims.find(key); same != claims.end()) {
    if (same->second.spelling == spelling)
      fail(at, where,
           "is also given in " + same->second.section + " (line " + std::to_string(same->second.origin.line) + ")");
    fail(at, where,
         "'" + spelling + "' and " + named(same->second) + " are two spellings of one key, " + key + ": give it once");
  }
  // A key it lies within is no conflict: the keys apply in the spec's order (set, then the
  // varied ones), so `set: {disturbance.sine: [...]}` and then a varied
  // disturbance.sine[0].amplitude refine the list set first.
  // A key within it: the claims that start with it and a '.' or a '[' (sorted, they follow it).
  for (const char next : {'.', '['}) {
    const std::string prefix = key + next;
    if (const auto inner = claims.lower_bound(prefix); inner != claims.end() && inner->first.starts_with(prefix))
      fail(at, where,
           "contains " + named(inner->second) +
               ", which it would override (given later, the outer key replaces it whole): "
               "give the outer key first, or one of them");
  }
  claims.emplace(key, KeyClaim{spelling, section, at});
}

/// Claims the leaves of a `set` entry: a mapping value sets only the keys it gives (so
/// `set: {controller: {k: 1}}` claims controller.k), anything else (a number, a text, a list,
/// which replaces the whole list) claims the key itself.
void claim_leaves(KeyClaims& claims, const YAML::Node& value, const std::string& key, const std::string& spelling,
                  const std::string& section, const Origin& at) {
  if (!value.IsMap() || value.size() == 0) {
    claim(claims, key, spelling, section, at);
    return;
  }
  for (const auto& item : value) {
    const std::string name = item.first.IsScalar() ? item.first.Scalar() : std::string("?");
    std::string inner;
    try {
      inner = canonical_key_path(key + "." + name);
    } catch (const ScenarioError& error) {
      fail(at, section + "." + spelling, error.problem());
    }
    claim_leaves(claims, item.second, inner, spelling + "." + name, section, at);
  }
}

/// The value of a distribution's key that names one number, whose SI unit is `unit`: the
/// bounds, mean and std may carry a unit it takes ("uniform: [-10 deg, 10 deg]").
Distribution read_distribution(const YamlReader& r, const YamlEntry& e, const std::string& path, double base_value,
                               std::string_view unit) {
  static constexpr std::array<std::string_view, 4> kinds{"uniform", "normal", "uniform_relative", "normal_relative"};
  const auto items = r.entries(e.value, e.origin, path, kinds);
  if (items.size() != 1)
    fail(r.at_value(e.value, e.origin), path,
         "expected exactly one of uniform, normal, uniform_relative, normal_relative, got " +
             std::to_string(items.size()));
  const YamlEntry& d = items.front();
  const std::string dpath = path + "." + d.key;
  const double spread = std::abs(base_value);
  if (d.key == "uniform") {
    const auto bounds = r.list(d.value, d.origin, dpath);
    if (bounds.size() != 2)
      fail(r.at_value(d.value, d.origin), dpath,
           "expected [low, high], got a list of " + std::to_string(bounds.size()));
    const double low = r.finite_number(bounds[0].value, bounds[0].origin, bounds[0].key, false, unit);
    const double high = r.finite_number(bounds[1].value, bounds[1].origin, bounds[1].key, false, unit);
    if (!(low <= high))
      fail(bounds[1].origin, dpath, "high " + format_number(high) + " must be >= low " + format_number(low));
    // low + (high - low) u: a width beyond the largest double drew inf for every case.
    if (!std::isfinite(high - low))
      fail(bounds[1].origin, dpath,
           "the width high - low = " + format_number(high) + " - " + format_number(low) +
               " overflows (every draw would be inf); keep it within 1.7e308");
    return {Distribution::Kind::uniform, low, high};
  }
  if (d.key == "normal") {
    static constexpr std::array<std::string_view, 2> keys{"mean", "std"};
    const auto params = r.entries(d.value, d.origin, dpath, keys);
    double mean = 0.0, deviation = 0.0;
    bool has_mean = false, has_deviation = false;
    for (const auto& p : params) {
      if (p.key == "mean") {
        mean = r.finite_number(p.value, p.origin, dpath + ".mean", false, unit);
        has_mean = true;
      } else {
        deviation = r.finite_number(p.value, p.origin, dpath + ".std", true, unit);
        has_deviation = true;
      }
    }
    if (!has_mean || !has_deviation)
      fail(r.at_value(d.value, d.origin), dpath + (has_mean ? ".std" : ".mean"), "missing");
    // A draw is mean + std z; Random::normal's polar method gives |z| <= sqrt(-2 ln 2^-104) < 12.1.
    if (!std::isfinite(std::abs(mean) + 13.0 * deviation))
      fail(r.at_value(d.value, d.origin), dpath + ".std",
           format_number(deviation) + " with mean " + format_number(mean) +
               " overflows (draws would be inf); keep |mean| + 13 std within 1.7e308");
    return {Distribution::Kind::normal, mean, deviation};
  }
  const double relative = r.finite_number(d.value, d.origin, dpath, true);
  // The bounds, and the width they span, must be finite too (as for uniform).
  if (!std::isfinite(2.0 * relative * spread + std::abs(base_value)))
    fail(r.at_value(d.value, d.origin), dpath,
         format_number(relative) + " times |" + format_number(base_value) +
             "| overflows (every draw would be inf); keep the spread within 1.7e308");
  if (d.key == "uniform_relative")
    return {Distribution::Kind::uniform, base_value - relative * spread, base_value + relative * spread};
  return {Distribution::Kind::normal, base_value, relative * spread};
}

}  // namespace

std::string override_text(const SweepValue& value) {
  // Texts quoted, so that one that looks like something else in YAML ("null", "1e3",
  // "a: b") stays the text it was; a text key accepts any string.
  return yaml_scalar(value);
}

std::string cell_text(const SweepValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  return format_number(std::get<double>(value));
}

double Distribution::sample(Random& random) const noexcept {
  if (kind == Kind::uniform) return a + (b - a) * random.uniform();
  return a + b * random.normal();
}

std::size_t SweepSpec::case_count() const noexcept {
  if (design == Design::monte_carlo) return monte_carlo_cases;
  // parse_sweep_spec kept the product <= max_sweep_cases; a spec built otherwise whose
  // product would wrap counts as the largest size_t rather than a small wrapped number.
  std::size_t n = 1;
  for (const SweepParameter& p : parameters)
    if (__builtin_mul_overflow(n, p.values.size(), &n)) return std::numeric_limits<std::size_t>::max();
  return n;
}

std::vector<SweepValue> SweepSpec::case_values(std::size_t index) const {
  if (index >= case_count())
    throw std::out_of_range("sweep case " + std::to_string(index) + " of " + std::to_string(case_count()));
  std::vector<SweepValue> values(parameters.size());
  if (design == Design::monte_carlo) {
    Random random(case_seed(seed, index));
    for (std::size_t k = 0; k < parameters.size(); ++k) values[k] = parameters[k].distribution.sample(random);
    return values;
  }
  // Mixed radix, last key fastest: the digits come off the low end from the last key back.
  for (std::size_t k = parameters.size(); k-- > 0;) {
    const std::size_t radix = parameters[k].values.size();
    values[k] = parameters[k].values[index % radix];
    index /= radix;
  }
  return values;
}

std::vector<std::string> SweepSpec::case_overrides(std::size_t index, ControllerType controller) const {
  std::vector<std::string> out = overrides;
  const std::vector<SweepValue> values = case_values(index);
  for (std::size_t k = 0; k < parameters.size(); ++k)
    out.push_back(parameters[k].key_path + "=" + override_text(values[k]));
  out.push_back("controller.type=" + std::string(to_string(controller)));
  return out;
}

LoadedScenario SweepSpec::case_scenario(std::size_t index, ControllerType controller) const {
  const std::vector<SweepValue> values = case_values(index);
  ScenarioTemplate scenario = base;
  for (std::size_t k = 0; k < parameters.size(); ++k) scenario.set(parameters[k].key, values[k]);
  scenario.set_controller(controller);
  return scenario.resolve();
}

std::vector<std::string> SweepSpec::key_paths() const {
  std::vector<std::string> out;
  for (const SweepParameter& p : parameters) out.push_back(p.key_path);
  return out;
}

SweepSpec parse_sweep_spec(std::string_view text, const std::string& file, const std::filesystem::path& directory,
                           std::optional<std::string_view> base_text) {
  const YamlReader r(file, true);
  const YAML::Node root = detail::load_mapping_document(text, file, "sweep spec");
  static constexpr std::array<std::string_view, 6> top{"base", "controllers", "set", "grid", "monte_carlo", "metric"};
  const auto entries = r.entries(root, r.at(root.Mark()), "", top);
  const auto find = [&](std::string_view key) -> const YamlEntry* {
    const auto it = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.key == key; });
    return it == entries.end() ? nullptr : &*it;
  };

  SweepSpec spec;
  spec.file = file;
  spec.text = std::string(text);
  const YamlEntry* base_entry = find("base");
  if (!base_entry) fail(r.at(root.Mark()), "base", "missing: the base scenario file, relative to the spec");
  const std::filesystem::path base_path(r.text(base_entry->value, base_entry->origin, "base"));
  spec.base_file = (base_path.is_absolute() ? base_path : directory / base_path).lexically_normal();

  Base base;
  base.file = spec.base_file.string();
  base.text = base_text ? std::string(*base_text) : detail::read_text_file(spec.base_file, "scenario", scenario_max_bytes);
  // Every key the spec names (set's leaves, grid's and draws' keys) in its one spelling:
  // two spellings of one key, or a key and a key within it, would let one silently
  // override the other, and cases.csv would list values that never ran.
  KeyClaims claims;
  if (const YamlEntry* set = find("set")) {
    for (const auto& e : r.entries(set->value, set->origin, "set", {})) {
      const std::string key = canonical_in(e, "set");
      if (key == "controller.type")
        fail(e.origin, "set.controller.type", "the controllers are given by 'controllers', not set");
      claim_leaves(claims, e.value, key, e.key, "set", e.origin);
      base.overrides.push_back(key + "=" + flow_yaml(e.value));
      base.marks.push_back(e.origin);
    }
  }
  read_base(base);
  spec.base = base.scenario;
  spec.base_text = base.text;
  spec.overrides = base.overrides;
  spec.warnings = base.loaded->warnings;
  spec.yaw_input = base.loaded->scenario.vessel.yaw_input();

  if (const YamlEntry* c = find("controllers")) {
    for (const auto& item : r.list(c->value, c->origin, "controllers")) {
      const std::string name = r.text(item.value, item.origin, item.key);
      const std::optional<ControllerType> type = parse_controller_type(name);
      if (!type) {
        // The registered controllers' names (control/controller.hpp), in registry order.
        std::array<std::string_view, Controllers::size> names;
        std::string listed;
        for (std::size_t i = 0; i < names.size(); ++i) {
          names[i] = to_string(all_controller_types[i]);
          listed += (i == 0 ? "" : ", ") + std::string(names[i]);
        }
        const std::optional<std::string> hint = detail::closest_name(name, names);
        fail(item.origin, item.key,
             "'" + name + "' is not one of " + listed + (hint ? " (did you mean '" + *hint + "'?)" : ""));
      }
      if (std::find(spec.controllers.begin(), spec.controllers.end(), *type) != spec.controllers.end())
        fail(item.origin, item.key, "'" + name + "' is given twice");
      spec.controllers.push_back(*type);
    }
    if (spec.controllers.empty()) fail(r.at_value(c->value, c->origin), "controllers", "the list is empty");
  } else {
    spec.controllers.push_back(base.loaded->scenario.controller.type);
  }

  // The primary index (SweepSpec::metric): a metric key as the outputs name it for the base
  // vessel (max_abs_yaw_moment for the Otter) or in the rudder's spelling.
  if (const YamlEntry* m = find("metric")) {
    const std::string name = r.text(m->value, m->origin, "metric");
    std::array<std::string, metric_fields.size()> keys;
    std::array<std::string_view, metric_fields.size()> views;
    std::string listed;
    bool found = false;
    for (std::size_t i = 0; i < metric_fields.size(); ++i) {
      keys[i] = spec.yaw_input.key(metric_fields[i].key);
      views[i] = keys[i];
      listed += (i == 0 ? "" : ", ") + keys[i];
      if (!found && (name == keys[i] || name == metric_fields[i].key)) {
        spec.metric = i;
        found = true;
      }
    }
    if (!found) {
      const std::optional<std::string> hint = detail::closest_name(name, views);
      fail(r.at_value(m->value, m->origin), "metric",
           "'" + name + "' is not one of " + listed + (hint ? " (did you mean '" + *hint + "'?)" : ""));
    }
  }

  const YamlEntry* grid = find("grid");
  const YamlEntry* monte_carlo = find("monte_carlo");
  if (grid && monte_carlo) fail(monte_carlo->origin, "monte_carlo", "give either grid or monte_carlo, not both");
  if (!grid && !monte_carlo) fail(r.at(root.Mark()), "", "missing: grid or monte_carlo, the cases to run");

  // A key both set and varied (or varied twice) would be varied silently over the other.
  const auto check_not_set = [&](const YamlEntry& e, const std::string& section, const std::string& key) {
    claim(claims, key, e.key, section, e.origin);
  };
  // cases x controllers runs are held in memory as rows: at most max_sweep_runs(keys).
  const auto check_runs = [&](const Origin& at, const std::string& where, std::size_t cases_so_far, std::size_t keys) {
    std::size_t runs = 0;
    if (__builtin_mul_overflow(cases_so_far, spec.controllers.size(), &runs) || runs > max_sweep_runs(keys))
      fail(at, where,
           std::to_string(cases_so_far) + " cases x " + std::to_string(spec.controllers.size()) +
               " controllers exceed the limit of " + std::to_string(max_sweep_runs(keys)) + " runs for a sweep of " +
               std::to_string(keys) + (keys == 1 ? " key" : " keys") + " (its rows must fit in " +
               std::to_string(sweep_memory_bytes / 1'000'000'000) + " GB of memory, docs/sweep.md)");
  };
  std::size_t cases = 1;
  if (grid) {
    spec.design = SweepSpec::Design::grid;
    for (const auto& e : r.entries(grid->value, grid->origin, "grid", {})) {
      const std::string key_path = canonical_in(e, "grid");
      const std::string where = "grid." + key_path;
      check_not_set(e, "grid", key_path);
      SweepParameter p{key_path, check_key_path(base, "grid", key_path, e.origin), {}, {}};
      for (const auto& item : r.list(e.value, e.origin, where)) {
        const std::string& item_path = item.key;
        if (p.key.is_number()) {
          // In the key's unit, or with one it takes ("10 deg"): the case runs the SI value.
          p.values.emplace_back(r.quantity(item.value, item.origin, item_path, p.key.unit()).value);
          continue;
        }
        // A text must also be one the key accepts (an enumeration's name), checked here once.
        const SweepValue value = r.text(item.value, item.origin, item_path);
        try {
          ScenarioTemplate(base.scenario).set(p.key, value);
        } catch (const ScenarioError& error) {
          fail(item.origin, "grid." + error.key_path(), error.problem());
        }
        p.values.push_back(value);
      }
      if (p.values.empty()) fail(r.at_value(e.value, e.origin), where, "the list is empty");
      if (__builtin_mul_overflow(cases, p.values.size(), &cases) || cases > max_sweep_cases)
        fail(e.origin, where,
             "the grid has more than " + std::to_string(max_sweep_cases) +
                 " cases (the limit that keeps a sweep's rows within " +
                 std::to_string(sweep_memory_bytes / 1'000'000'000) + " GB of memory, docs/sweep.md)");
      check_runs(e.origin, where, cases, spec.parameters.size() + 1);
      spec.parameters.push_back(std::move(p));
    }
  } else {
    spec.design = SweepSpec::Design::monte_carlo;
    static constexpr std::array<std::string_view, 3> keys{"seed", "cases", "draws"};
    const auto mc = r.entries(monte_carlo->value, monte_carlo->origin, "monte_carlo", keys);
    bool has_seed = false, has_cases = false, has_draws = false;
    const YamlEntry* cases_entry = nullptr;
    for (const auto& e : mc) {
      if (e.key == "seed") {
        spec.seed = r.whole(e.value, e.origin, "monte_carlo.seed", 0, std::numeric_limits<std::uint64_t>::max());
        has_seed = true;
      } else if (e.key == "cases") {
        spec.monte_carlo_cases = r.whole(e.value, e.origin, "monte_carlo.cases", 1, max_sweep_cases);
        cases_entry = &e;
        has_cases = true;
      } else {
        has_draws = true;
        for (const auto& d : r.entries(e.value, e.origin, "monte_carlo.draws", {})) {
          const std::string key_path = canonical_in(d, "monte_carlo.draws");
          const std::string where = "monte_carlo.draws." + key_path;
          check_not_set(d, "monte_carlo.draws", key_path);
          ScenarioTemplate::Key key = check_key_path(base, "monte_carlo.draws", key_path, d.origin);
          // The base value is the resolved one: an omitted design model's is the vessel's.
          const SweepValue base_value = key.value_in(base.loaded->scenario);
          if (!key.is_number())
            fail(d.origin, where,
                 "is not a number ('" + std::get<std::string>(base_value) +
                     "'): draw numbers only; a grid can list other values");
          const Distribution distribution = read_distribution(r, d, where, std::get<double>(base_value), key.unit());
          spec.parameters.push_back(SweepParameter{key_path, std::move(key), {}, distribution});
        }
      }
    }
    const std::array<std::pair<bool, std::string_view>, 3> required{
        {{has_seed, "seed"}, {has_cases, "cases"}, {has_draws, "draws"}}};
    for (const auto& [has, key] : required)
      if (!has) fail(monte_carlo->origin, "monte_carlo." + std::string(key), "missing");
    check_runs(cases_entry->origin, "monte_carlo.cases", spec.monte_carlo_cases, spec.parameters.size());
  }

  // The note the scenario parser gives for an omitted design model matters more here: a
  // varied vessel key then moves the design model too, so the controller knows every vessel.
  if (base.loaded->scenario.controller_model_from_vessel) {
    const auto vessel = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                                     [](const SweepParameter& p) { return p.key_path.starts_with("vessel."); });
    if (vessel != spec.parameters.end())
      spec.notes.push_back(file + ": " + vessel->key_path +
                           " is varied and the base scenario gives no controller.model: the design model follows "
                           "the vessel in every case; set controller.model to hold it fixed");
  }
  spec.hash = hex16(fnv1a(base.text, fnv1a(std::string(text) + '\0', fnv1a("trackline sweep 1\n"))));
  return spec;
}

SweepSpec load_sweep_spec(const std::filesystem::path& file) {
  const std::string text = detail::read_text_file(file, "sweep spec", scenario_max_bytes);
  return parse_sweep_spec(text, file.string(), file.parent_path());
}

std::optional<Shard> parse_shard(std::string_view text) noexcept {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto whole = [](std::string_view digits, std::size_t& out) {
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return !digits.empty() && ec == std::errc{} && end == digits.data() + digits.size();
  };
  Shard shard;
  if (!whole(text.substr(0, slash), shard.index) || !whole(text.substr(slash + 1), shard.count)) return std::nullopt;
  if (shard.count == 0 || shard.index >= shard.count || shard.count > max_sweep_shards) return std::nullopt;
  return shard;
}

}  // namespace trackline::io
