/// @file
/// trackline._trackline: the C++ side of the Python package `trackline` (docs/python.md).
/// The parameter classes are generated here from the field tables (core/fields.hpp) at module
/// init; scenarios are read by the C++ scenario reader, so every message is the CLI's; the
/// runs reuse the library's and the io layer's functions (simulate_recorded, summary_json,
/// run_sweep, the trajectory row formatter) with the GIL released. The Python layer
/// (python/trackline/__init__.py) turns the raw results into numpy arrays and dicts.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/quantity.hpp"
#include "trackline/output/cost.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/json.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"
#include "trackline/sim/batch.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/gain_design.hpp"
#include "trackline/sim/manoeuvre.hpp"
#include "trackline/sim/scenario.hpp"
#include "trackline/sim/stop.hpp"
#include "trackline/study/compare.hpp"
#include "trackline/study/identify_run.hpp"
#include "trackline/study/manoeuvre_summary.hpp"
#include "trackline/study/parallel.hpp"
#include "trackline/study/recorded_run.hpp"
#include "trackline/study/report_page.hpp"
#include "trackline/study/sweep.hpp"
#include "trackline/study/tune.hpp"
#include "trackline/version.hpp"

namespace py = pybind11;

namespace trackline::python {
namespace {

// ---- names and docstrings ------------------------------------------------------------------

/// The unqualified name of S ("TlcParams"), from the compiler's signature of this function.
template <class S>
std::string type_name() {
  std::string_view f = __PRETTY_FUNCTION__;  // "... [with S = trackline::TlcParams; ...]"
  const std::size_t start = f.find("S = ") + 4;
  std::size_t end = f.find_first_of(";]", start);
  std::string_view full = f.substr(start, end - start);
  // The double form of a type generic over the scalar, BasicX<double>, is X (`using X =
  // BasicX<double>`, core/lanes.hpp): its name is the alias's.
  constexpr std::string_view generic = "Basic", of_double = "<double>";
  if (full.ends_with(of_double)) {
    const std::size_t colon = full.substr(0, full.size() - of_double.size()).rfind("::");
    const std::string_view name = colon == std::string_view::npos ? full : full.substr(colon + 2);
    if (name.starts_with(generic))
      return std::string(name.substr(generic.size(), name.size() - generic.size() - of_double.size()));
  }
  const std::size_t colon = full.rfind("::");
  return std::string(colon == std::string_view::npos ? full : full.substr(colon + 2));
}

/// Storage for the docstrings handed to pybind11 (which keeps the pointers): they live as
/// long as the module.
const char* keep(std::string text) {
  static std::deque<std::string> texts;
  texts.push_back(std::move(text));
  return texts.back().c_str();
}

// ---- exceptions ---------------------------------------------------------------------------

PyObject* scenario_error = nullptr;
PyObject* parameter_error = nullptr;
PyObject* input_error = nullptr;

/// Raises `type(message)` with the attributes `attributes` set on the instance.
void raise(PyObject* type, const char* message, const std::vector<std::pair<const char*, py::object>>& attributes) {
  py::object exception = py::reinterpret_borrow<py::object>(type)(py::str(message));
  for (const auto& [name, value] : attributes) exception.attr(name) = value;
  PyErr_SetObject(type, exception.ptr());
}

py::object position(int value) { return value > 0 ? py::object(py::int_(value)) : py::object(py::none()); }

void translate_exceptions(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const io::ScenarioError& e) {
    // The message holds every error the reader found, one a line (ScenarioError::report);
    // the attributes are the first's.
    raise(scenario_error, e.report().c_str(),
          {{"file", py::str(e.file())},
           {"line", position(e.line())},
           {"column", position(e.column())},
           {"key_path", py::str(e.key_path())},
           {"problem", py::str(e.problem())}});
  } catch (const io::OptionError& e) {
    // The CLI's message: "--rudder: is an open-loop trial's amplitude; ...".
    const std::string message = e.where() + ": " + e.what();
    raise(parameter_error, message.c_str(),
          {{"file", py::none()},
           {"line", py::none()},
           {"column", py::none()},
           {"key_path", py::str(e.where())},
           {"problem", py::str(e.what())}});
  } catch (const ParameterError& e) {
    raise(parameter_error, e.what(),
          {{"file", py::none()},
           {"line", py::none()},
           {"column", py::none()},
           {"key_path", py::str(e.where())},
           {"problem", py::str(e.what())}});
  } catch (const io::InputError& e) {
    raise(input_error, e.what(), {});
  }
}

// ---- parameter classes from the field tables ---------------------------------------------

template <class S>
void bind_struct(py::module_& m);

/// What the stubs and the generic helpers of __init__.py need of a generated class: the keys
/// in file order and each key's type as a stub annotation.
struct ClassInfo {
  std::vector<std::string> keys;
  std::vector<std::pair<std::string, std::string>> types;
  void add(std::string_view key, std::string type) {
    keys.emplace_back(key);
    types.emplace_back(std::string(key), std::move(type));
  }
};

/// A number property's value from Python: a float, or a str with a unit the field takes
/// ("35 deg" for a field in rad, core/quantity.hpp), as a scenario file may give it.
/// @throws ValueError for a str that is no number with such a unit.
double number_from_python(const std::variant<double, std::string>& value, const NumberInfo& info) {
  if (const auto* number = std::get_if<double>(&value)) return *number;
  const std::string& text = std::get<std::string>(value);
  const QuantityRead read = parse_quantity(text, info.unit);
  if (read.quantity) return read.quantity->value;
  throw py::value_error(
      std::string(info.key) + ": " +
      (!read.problem.empty() ? read.problem : "'" + text + "' is no number with a unit (e.g. '35 deg' for an angle)"));
}

std::string number_doc(const NumberInfo& info) {
  std::string doc = std::string(info.doc) + " [" + std::string(info.unit) + "]; " + info.docs_rule();
  if (!info.source.empty()) doc += ". Default: " + std::string(info.source);
  return doc + ".";
}

std::string field_doc(const FieldDoc& info, std::string_view extra = {}) {
  std::string doc(info.doc);
  if (!extra.empty()) doc += " " + std::string(extra);
  if (!info.source.empty()) doc += ". Default: " + std::string(info.source);
  return doc + ".";
}

/// Adds to `cls` (the Python class of H) a property for every field of S's table, S reached
/// from H by `access`; embedded structs' fields are spliced in, as in the scenario file.
/// Sections are returned by reference (an edit of `p.fdo.beta` changes `p`) unless `readonly`,
/// when every property is a read-only copy.
template <class H, class S, class Access>
void bind_fields(py::module_& m, py::class_<H>& cls, Access access, bool readonly, ClassInfo& info) {
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& f) {
              using Field = std::remove_cvref_t<decltype(f)>;
              if constexpr (detail::is_a<Field, EmbeddedFields>) {
                using T = typename Field::Value;
                bind_fields<H, T>(
                    m, cls, [access, f](H& h) -> T& { return f.ref(access(h)); }, readonly, info);
              } else {
                const char* key = keep(std::string(f.key));
                if constexpr (detail::is_a<Field, NumberField>) {
                  info.add(f.key, "float");
                  auto get = [access, f](H& h) { return f.get(access(h)); };
                  const char* doc = keep(number_doc(f));
                  if (readonly)
                    cls.def_property_readonly(key, get, doc);
                  else
                    cls.def_property(
                        key, get,
                        [access, f](H& h, const std::variant<double, std::string>& v) {
                          f.set(access(h), number_from_python(v, f));
                        },
                        doc);
                } else if constexpr (detail::is_a<Field, ChoiceField>) {
                  std::string names, literal;
                  for (const auto& v : f.values) {
                    names += (names.empty() ? "" : ", ") + std::string(f.name(v));
                    literal += (literal.empty() ? "'" : ", '") + std::string(f.name(v)) + "'";
                  }
                  info.add(f.key, "Literal[" + literal + "]");
                  const char* doc = keep(field_doc(f, "(one of: " + names + ")"));
                  auto get = [access, f](H& h) { return std::string(f.name(f.get(access(h)))); };
                  if (readonly) {
                    cls.def_property_readonly(key, get, doc);
                  } else {
                    cls.def_property(
                        key, get,
                        [access, f, names](H& h, const std::string& name) {
                          for (const auto& v : f.values)
                            if (f.name(v) == name) {
                              f.set(access(h), v);
                              return;
                            }
                          throw py::value_error(std::string(f.key) + ": '" + name + "' is not one of " + names);
                        },
                        doc);
                  }
                } else if constexpr (detail::is_a<Field, SectionField>) {
                  using T = typename Field::Value;
                  bind_struct<T>(m);
                  info.add(f.key, type_name<T>());
                  const char* doc = keep(field_doc(f));
                  if (readonly) {
                    cls.def_property_readonly(key, [access, f](H& h) { return T(f.get(access(h))); }, doc);
                  } else {
                    cls.def_property(
                        key, py::cpp_function([access, f](H& h) -> T& { return f.ref(access(h)); },
                                              py::return_value_policy::reference_internal),
                        py::cpp_function([access, f](H& h, const T& v) { f.ref(access(h)) = v; }), doc);
                  }
                } else if constexpr (detail::is_a<Field, ListField>) {
                  using T = typename Field::Item;
                  bind_struct<T>(m);
                  info.add(f.key, "list[" + type_name<T>() + "]");
                  const char* doc = keep(field_doc(f, "(a list: assign a whole list to change it)"));
                  auto get = [access, f](H& h) { return std::vector<T>(f.get(access(h))); };
                  if (readonly)
                    cls.def_property_readonly(key, get, doc);
                  else
                    cls.def_property(key, get, [access, f](H& h, const std::vector<T>& v) { f.ref(access(h)) = v; },
                                     doc);
                } else if constexpr (detail::is_a<Field, CoordinatesField>) {
                  using T = typename Field::Value;
                  info.add(f.key, Field::is_list ? "list[list[float]]" : "list[float]");
                  const char* doc = keep(field_doc(f, "[" + std::string(f.unit) + "]"));
                  auto get = [access, f](H& h) { return T(f.get(access(h))); };
                  if (readonly)
                    cls.def_property_readonly(key, get, doc);
                  else
                    cls.def_property(key, get, [access, f](H& h, const T& v) { f.ref(access(h)) = v; }, doc);
                } else if constexpr (detail::is_a<Field, TextField>) {
                  info.add(f.key, "str");
                  auto get = [access, f](H& h) { return std::string(f.get(access(h))); };
                  const char* doc = keep(field_doc(f));
                  if (readonly)
                    cls.def_property_readonly(key, get, doc);
                  else
                    cls.def_property(key, get, [access, f](H& h, const std::string& v) { f.ref(access(h)) = v; },
                                     doc);
                }
              }
            }(field),
            ...);
      },
      fields_of<S>());
}

/// Sets the class attributes `_fields` (keys in file order) and `_field_types` (key -> stub
/// annotation) that __init__.py and the stub generator read.
template <class H>
void set_class_info(py::class_<H>& cls, const ClassInfo& info) {
  py::tuple keys(info.keys.size());
  for (std::size_t i = 0; i < info.keys.size(); ++i) keys[i] = py::str(info.keys[i]);
  py::dict types;
  for (const auto& [key, type] : info.types) types[py::str(key)] = py::str(type);
  cls.attr("_fields") = keys;
  cls.attr("_field_types") = types;
}

/// Registers S (once) as a Python class named as in C++, with a property per field of its
/// table; the defaults are those of the default-constructed struct.
template <class S>
void bind_struct(py::module_& m) {
  if (py::detail::get_type_info(typeid(S))) return;
  const std::string name = type_name<S>();
  py::class_<S> cls(m, keep(name),
                    keep("Parameters " + name + ", generated from its field table (the scenario keys; "
                         "docs/scenario-format.md). Constructed with the defaults; keyword arguments set fields."));
  cls.def(py::init<>());
  cls.def("__copy__", [](const S& s) { return S(s); });
  cls.def("__deepcopy__", [](const S& s, const py::dict&) { return S(s); });
  ClassInfo info;
  bind_fields<S, S>(
      m, cls, [](S& s) -> S& { return s; }, false, info);
  set_class_info(cls, info);
}

// ---- scenarios ------------------------------------------------------------------------------

/// A scenario as the CLI reads one: its text, the file name its messages give, the overrides
/// applied in order, and the parse.
struct PyScenario {
  std::string text;
  std::string file;
  std::vector<std::string> overrides;
  io::LoadedScenario loaded;

  static PyScenario parse(std::string text, std::string file, std::vector<std::string> overrides) {
    io::LoadedScenario loaded = io::parse_scenario(text, file, overrides);
    return PyScenario{std::move(text), std::move(file), std::move(overrides), std::move(loaded)};
  }
};

/// A scenario as `trackline manoeuvre` and `identify` read one (ScenarioUse::vessel_only: no
/// path or controller model needed): the file at `path` when given, else `text` named `file`,
/// with `overrides` (the --set texts) in order.
Scenario vessel_scenario(const std::optional<std::filesystem::path>& path, std::string text, const std::string& file,
                         const std::vector<std::string>& overrides) {
  if (path) text = io::detail::read_text_file(*path, "scenario", io::scenario_max_bytes);
  return io::parse_scenario(text, path ? path->string() : file, overrides, ScenarioUse::vessel_only).scenario;
}

// ---- results --------------------------------------------------------------------------------

/// The recorded samples as a (columns x rows) table whose row i is the trajectory CSV's
/// column i: each CSV row is formatted by the one row formatter and read back (the shortest
/// round-trip form reads back to the same bits), so the columns and their order are the
/// CSV's by construction.
std::vector<double> trajectory_table(const std::vector<Sample>& samples) {
  const std::size_t columns = io::trajectory_columns().size();
  std::vector<double> table(columns * samples.size());
  io::TrajectoryRowBuffer buffer;
  for (std::size_t row = 0; row < samples.size(); ++row) {
    const std::string_view text = io::format_trajectory_row(samples[row], buffer);
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (std::size_t c = 0; c < columns; ++c) {
      double value = 0.0;
      const std::from_chars_result r = std::from_chars(p, end, value);
      if (r.ec != std::errc()) throw std::logic_error("trajectory row does not read back: " + std::string(text));
      table[c * samples.size() + row] = value;
      p = r.ptr + 1;  // past ',' or the final '\n'
    }
  }
  return table;
}

py::array_t<double> to_array(const std::vector<double>& table, std::size_t rows) {
  const std::size_t columns = io::trajectory_columns().size();
  py::array_t<double> array({columns, rows});
  std::copy(table.begin(), table.end(), array.mutable_data());
  return array;
}

// ---- cost limits and Ctrl-C ------------------------------------------------------------------

/// The thread that imported the module: the one on which PyErr_CheckSignals runs Python's
/// signal handlers (CPython runs them only on its main thread).
std::thread::id signal_thread;
/// A handler raised during the current call: every run of it stops.
std::atomic<bool> interrupted{false};

/// The runner's stop check (sim/stop.hpp) while a call runs: on the signal thread, take the
/// GIL and run the pending signal handlers; one that raises (Ctrl-C's KeyboardInterrupt) stops
/// every run of the call, its exception left set for the call to raise. Other threads only read
/// the flag. Polled every stop_poll_steps steps, so the GIL is taken a few times a second.
bool python_stop() noexcept {
  if (interrupted.load(std::memory_order_relaxed)) return true;
  if (std::this_thread::get_id() != signal_thread) return false;
  const PyGILState_STATE state = PyGILState_Ensure();
  const bool raised = PyErr_CheckSignals() != 0;
  PyGILState_Release(state);
  if (raised) interrupted.store(true, std::memory_order_relaxed);
  return raised;
}

/// Runs `body` (which releases the GIL itself) with python_stop installed; a run it stopped
/// (RunStopped) raises what the signal handler raised, nothing kept of the call's results.
template <class F>
auto interruptible(F&& body) {
  interrupted.store(false, std::memory_order_relaxed);
  const StopCheck previous = set_stop_check(&python_stop);
  struct Restore {
    StopCheck previous;
    ~Restore() { set_stop_check(previous); }
  } restore{previous};
  try {
    return body();
  } catch (const RunStopped&) {
    if (PyErr_Occurred() == nullptr) PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
}

/// The cost limits of the CLI (output/cost.hpp) for a Python call (GIL held): refused with
/// ParameterError unless `allow_long`, else a RuntimeWarning with the estimate.
void check_python_cost(const io::RunCost& cost, std::string_view what, bool allow_long) {
  io::check_cost(cost, what, "pass allow_long=True", allow_long, [](const std::string& estimate) {
    if (PyErr_WarnEx(PyExc_RuntimeWarning, estimate.c_str(), 2) != 0) throw py::error_already_set();
  });
}

/// Bytes Python holds per recorded row: the samples, the table of doubles and its array.
double python_row_bytes() {
  return static_cast<double>(sizeof(Sample) + 2 * sizeof(double) * io::trajectory_columns().size());
}

/// What one run gives Python: summary.json's text, the trajectory table and its column
/// names (the vessel's yaw-input columns named for it: yaw_moment_n_m for the Otter).
struct RawRun {
  std::string summary;
  std::vector<double> table;
  std::size_t rows = 0;
  std::vector<std::string> columns;
};

/// A finished run of `scenario` formatted for Python (no Python object touched: GIL-free).
/// `controller`, when given, names the controller in the summary in place of controller.type
/// (a controller written in Python).
RawRun raw_run(const Scenario& scenario, const RunResult& result, const std::vector<Sample>& samples,
               const RouteStatistics& route, const std::string& controller = {}) {
  RawRun raw;
  io::Json summary = io::summary_json(scenario, result);
  if (!controller.empty()) summary["controller"] = controller;
  // The route's pieces and corners as run's summary.json has them (M86-M87).
  if (!route.empty()) summary["route"] = io::route_statistics_json(route);
  raw.summary = io::json_text(summary);
  raw.table = trajectory_table(samples);
  raw.rows = samples.size();
  raw.columns = io::trajectory_columns(scenario.vessel.yaw_input());
  return raw;
}

/// Simulates and formats one scenario, validated where it was read (no Python object
/// touched: GIL-free).
RawRun run_scenario(const Validated<Scenario>& scenario) {
  const io::RecordedRun run = io::simulate_recorded(scenario);
  return raw_run(*scenario, run.result, run.samples, run.route);
}

py::tuple to_python(const RawRun& raw) {
  return py::make_tuple(py::str(raw.summary), to_array(raw.table, raw.rows), raw.columns);
}

/// The controllers named in `names` in that order, every registered one if empty; unknown or
/// repeated names raise ValueError with the CLI's words (study/compare.hpp).
std::vector<ControllerType> controller_list(const std::vector<std::string>& names) {
  auto types = io::controller_types(names);
  if (const std::string* problem = std::get_if<std::string>(&types)) throw py::value_error(*problem);
  return std::get<std::vector<ControllerType>>(std::move(types));
}

/// `lanes=` as `--lanes` reads it (parse_lanes): "auto", "off", "2", "4" or "8" (Python passes
/// an int as its text). @throws ParameterError naming `what`'s lanes otherwise.
std::size_t lanes_option(const std::string& lanes, const char* what) {
  if (const std::optional<std::size_t> n = parse_lanes(lanes)) return *n;
  throw ParameterError(std::string(what) + ".lanes", "'" + lanes + "' is not auto, off, 2, 4 or 8");
}

unsigned job_count(std::optional<unsigned> jobs) {
  return jobs && *jobs > 0 ? *jobs : std::max(1u, std::thread::hardware_concurrency());
}

// ---- sampled controllers ----------------------------------------------------------------------

template <class List>
struct SampledVariantOf;
template <class... C>
struct SampledVariantOf<ControllerList<C...>> {
  using type = std::variant<Sampled<C>...>;
};
/// Sampled<C> of every registered controller C.
using AnySampled = SampledVariantOf<Controllers>::type;

/// A registered controller run by Sampled<C> (control/sampled.hpp), for a loop written in Python.
struct PyController {
  ControllerParams params;
  AnySampled sampled;

  explicit PyController(const ControllerParams& p) : params(p), sampled(make(p)) {}

  static AnySampled make(const ControllerParams& p) {
    p.validate();
    return visit_controller_type(p.type, [&]<class C>(std::type_identity<C>) -> AnySampled {
      return AnySampled(std::in_place_type<Sampled<C>>, params_for<C>(p));
    });
  }
};

// ---- controllers written in Python ---------------------------------------------------------------

/// The optional attribute `attribute` of `object` as text (called first if it is a method).
std::optional<std::string> text_attribute(const py::object& object, const char* attribute) {
  if (!py::hasattr(object, attribute)) return std::nullopt;
  py::object value = object.attr(attribute);
  if (PyCallable_Check(value.ptr())) value = value();
  return py::str(value).cast<std::string>();
}

/// A controller written in Python (docs/python.md, "Your own controller") as the loop's
/// ExternalController (sim/external_controller.hpp): `update(m) -> float` [rad], optional
/// `reset()`, `on_path_switch(before, after) -> float | None` and `name`/`display_name`.
/// Constructed and destroyed with the GIL held; the run releases it and each call takes it
/// for itself. What a call raises is thrown as py::error_already_set (the Python exception
/// and its traceback), which ends the run and which simulate() rethrows after it.
class PyExternal final : public ExternalController {
 public:
  explicit PyExternal(py::object object) : object_(std::move(object)) {
    const std::string type = py::str(py::type::handle_of(object_).attr("__name__")).cast<std::string>();
    if (!py::hasattr(object_, "update") || !PyCallable_Check(object_.attr("update").ptr()))
      throw py::type_error(
          "a controller is a registered name (str) or an object with a method update(m) -> float "
          "(the rudder command [rad]); " +
          type + " has no update()");
    update_ = object_.attr("update");
    if (py::hasattr(object_, "reset")) reset_ = object_.attr("reset");
    if (py::hasattr(object_, "on_path_switch")) switch_ = object_.attr("on_path_switch");
    name_ = text_attribute(object_, "name").value_or(type);
    display_name_ = text_attribute(object_, "display_name").value_or(name_);
  }

  double update(const ControllerInput& input) override {
    py::gil_scoped_acquire gil;
    return command(update_(input), "update()");
  }
  void reset() override {
    py::gil_scoped_acquire gil;
    if (reset_) reset_();
  }
  std::optional<double> on_path_switch(const ControllerInput& before, const ControllerInput& after) override {
    py::gil_scoped_acquire gil;
    if (!switch_) return std::nullopt;
    const py::object result = switch_(before, after);
    if (result.is_none()) return std::nullopt;
    return command(result, "on_path_switch()");
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::string display_name() const override { return display_name_; }

 private:
  /// A returned value as the command [rad]: a float, or anything with __float__ (an int, a
  /// numpy scalar); else TypeError naming the method (GIL held).
  [[nodiscard]] double command(const py::object& value, const char* method) const {
    const double v = PyFloat_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred() != nullptr) {
      PyErr_Clear();
      const std::string type = py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
      PyErr_SetString(
          PyExc_TypeError,
          (name_ + "." + method + " returned " + type + ", not a float (the rudder command [rad])").c_str());
      throw py::error_already_set();
    }
    return v;
  }

  py::object object_;
  py::object update_;
  py::object reset_;
  py::object switch_;
  std::string name_;
  std::string display_name_;
};

}  // namespace
}  // namespace trackline::python

// ---- the module ---------------------------------------------------------------------------------

PYBIND11_MODULE(_trackline, m) {
  using namespace trackline;
  using namespace trackline::python;
  m.doc() = "The C++ core of the trackline package (see the package `trackline` and docs/python.md).";
  m.attr("__version__") = std::string(trackline::version);
  m.attr("__revision__") = std::string(trackline::build_revision());
  signal_thread = std::this_thread::get_id();  // python_stop runs the signal handlers here

  scenario_error = PyErr_NewExceptionWithDoc(
      "trackline.ScenarioError",
      "An invalid scenario, override or sweep spec. str() is the CLI's message "
      "'file:line:col: key.path: problem', one line per error when a file has several (at most 20, "
      "then their count); the attributes file, line, column (None when unknown), key_path and problem "
      "hold the first's parts.",
      PyExc_ValueError, nullptr);
  parameter_error = PyErr_NewExceptionWithDoc(
      "trackline.ParameterError",
      "A parameter object that breaks a documented rule (e.g. 'controller.fdo.beta = -1 must be finite and > 0'); "
      "key_path names the field. A ScenarioError whose file and line are None.",
      scenario_error, nullptr);
  input_error = PyErr_NewExceptionWithDoc("trackline.InputError", "A scenario or sweep file that cannot be read.",
                                          PyExc_OSError, nullptr);
  m.attr("ScenarioError") = py::handle(scenario_error);
  m.attr("ParameterError") = py::handle(parameter_error);
  m.attr("InputError") = py::handle(input_error);
  py::register_exception_translator(&translate_exceptions);

  // The parameter classes, one per struct with a field table, reached from Scenario's table.
  bind_struct<ControllerParams>(m);
  {
    py::class_<PyScenario> scenario(m, "Scenario",
                                    "A validated scenario, read as the CLI reads one. Immutable: its sections "
                                    "are copies; derive a changed scenario with with_overrides().");
    scenario.def_static(
        "from_file",
        [](const std::filesystem::path& path) {
          std::string text = io::detail::read_text_file(path, "scenario", io::scenario_max_bytes);
          return PyScenario::parse(std::move(text), path.string(), {});
        },
        py::arg("path"), "Reads a scenario file (YAML, docs/scenario-format.md).");
    scenario.def_static(
        "from_text",
        [](std::string text, std::string file) { return PyScenario::parse(std::move(text), std::move(file), {}); },
        py::arg("text"), py::arg("file") = "<text>", "Parses scenario text; `file` names it in messages.");
    scenario.def(
        "_with_override_texts",
        [](const PyScenario& s, const std::vector<std::string>& overrides) {
          std::vector<std::string> all = s.overrides;
          all.insert(all.end(), overrides.begin(), overrides.end());
          return PyScenario::parse(s.text, s.file, std::move(all));
        },
        py::arg("overrides"));
    scenario.def_property_readonly("text", [](const PyScenario& s) { return s.text; }, "The text read.");
    scenario.def_property_readonly("file", [](const PyScenario& s) { return s.file; },
                                   "The file name the messages give.");
    scenario.def_property_readonly("overrides", [](const PyScenario& s) { return s.overrides; },
                                   "The overrides applied, as the CLI's --set texts.");
    scenario.def_property_readonly("notes", [](const PyScenario& s) { return s.loaded.notes; },
                                   "Facts the parser noticed (the CLI's 'note:' lines).");
    scenario.def_property_readonly("warnings", [](const PyScenario& s) { return s.loaded.warnings; },
                                   "Suspicious but valid values (the CLI's 'warning:' lines).");
    scenario.def_property_readonly(
        "controller_model_from_vessel", [](const PyScenario& s) { return s.loaded.scenario.controller_model_from_vessel; },
        "True when the scenario gave no controller.model: the design model is the vessel.");
    scenario.def(
        "resolved_controller", [](const PyScenario& s) { return s.loaded.scenario.resolved_controller(); },
        "The controller parameters the run uses (the design model resolved), a ControllerParams.");
    scenario.def(
        "to_yaml", [](const PyScenario& s, bool comments) { return io::to_yaml(s.loaded.scenario, comments); },
        py::arg("comments") = false, "The resolved scenario as YAML (as `trackline check` prints it).");
    scenario.def(py::pickle(
        [](const PyScenario& s) { return py::make_tuple(s.text, s.file, s.overrides); },
        [](const py::tuple& t) {
          return PyScenario::parse(t[0].cast<std::string>(), t[1].cast<std::string>(),
                                   t[2].cast<std::vector<std::string>>());
        }));
    ClassInfo info;
    // Bound read-only (no setter is registered), so nothing writes through the reference:
    // the scenario stays the one validated when it was read.
    bind_fields<PyScenario, Scenario>(
        m, scenario, [](PyScenario& s) -> Scenario& { return const_cast<Scenario&>(s.loaded.scenario); }, true, info);
    set_class_info(scenario, info);
  }

  m.def(
      "_design",
      [](const PyScenario& s) {
        // The rule on the scenario as read (its gains already derived or given, as it runs).
        const Scenario& scenario = s.loaded.scenario;
        const GainDesign design = scenario_gain_design(scenario);
        py::list rows;
        for (const DesignedGain& gain : design.gains) {
          py::dict row;
          row["key"] = "controller." + std::string(gain.key);
          row["used_by"] = std::string(gain.used_by);
          row["value"] = gain.value;
          row["reason"] = gain.reason;
          row["derived"] = gain.derived;
          rows.append(std::move(row));
        }
        return py::make_tuple(std::string(to_string(scenario.controller.type)), std::move(rows));
      },
      py::arg("scenario"));

  m.def(
      "_tune",
      [](const PyScenario* scenario, const std::optional<std::filesystem::path>& file, const std::string& text,
         const std::string& name, const std::filesystem::path& directory, const std::optional<std::string>& controller,
         const std::string& metric, const std::vector<std::string>& bounds, const std::vector<std::string>& constraints,
         const std::string& aggregate, const std::string& algorithm, std::size_t max_evaluations, std::uint64_t seed,
         std::optional<unsigned> jobs, const std::string& lanes, bool allow_long) {
        // The options as `trackline tune` reads them: the same messages for the same mistakes.
        io::TuneOptions options;
        if (controller) {
          const std::optional<ControllerType> c = parse_controller_type(*controller);
          if (!c) throw ParameterError("tune", "controller '" + *controller + "' is not a registered controller");
          options.controller = *c;
        }
        const std::optional<io::TuneAggregate> a = parse_spelling<io::TuneAggregate>(aggregate);
        if (!a) throw ParameterError("tune", "aggregate '" + aggregate + "' is not mean or max");
        const std::optional<io::TuneAlgorithm> g = parse_spelling<io::TuneAlgorithm>(algorithm);
        if (!g)
          throw ParameterError("tune",
                               "algorithm '" + algorithm +
                                   "' is not LN_SBPLX, LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA or GN_CRS2_LM+LN_SBPLX");
        options.aggregate = *a;
        options.algorithm = *g;
        options.max_evaluations = max_evaluations;
        options.seed = seed;
        options.jobs = job_count(jobs);
        options.lanes = lanes_option(lanes, "tune");
        for (const std::string& b : bounds) options.bounds.push_back(io::parse_tune_bound(b));
        std::optional<io::TuneProblem> problem;
        {
          py::gil_scoped_release release;
          if (scenario) {
            const YawInput& input = scenario->loaded.scenario.vessel.yaw_input();
            options.metric = io::tune_metric(metric, "metric", input);
            for (const std::string& c : constraints) options.constraints.push_back(io::parse_tune_constraint(c, input));
            problem.emplace(io::make_tune_problem(
                io::ScenarioTemplate(scenario->text, scenario->file, scenario->overrides), scenario->file, options));
            problem->replay_overrides = scenario->overrides;
          } else {
            const io::SweepSpec spec = file ? io::load_sweep_spec(*file) : io::parse_sweep_spec(text, name, directory);
            options.metric = io::tune_metric(metric, "metric", spec.yaw_input);
            for (const std::string& c : constraints)
              options.constraints.push_back(io::parse_tune_constraint(c, spec.yaw_input));
            problem.emplace(io::make_tune_problem(spec, options));
          }
        }
        check_python_cost(io::estimate_tune(*problem, options), "tune", allow_long);
        std::optional<io::TuneResult> result;
        interruptible([&] {
          py::gil_scoped_release release;
          result.emplace(io::run_tune(*problem, options));
        });
        py::list history;
        for (const io::TuneEvaluation& e : result->history) {
          py::dict gains;
          for (std::size_t i = 0; i < problem->bounds.size(); ++i) gains[py::str(problem->bounds[i].key)] = e.values[i];
          py::dict row;
          row["index"] = e.index;
          row["gains"] = gains;
          row["value"] = e.objective;
          row["constraints"] = e.constraint_values;
          row["failed_cases"] = e.failed_cases;
          row["feasible"] = e.feasible;
          row["penalised"] = e.penalised;
          history.append(std::move(row));
        }
        return py::make_tuple(io::json_text(io::tune_json(*problem, options, *result)), std::move(history),
                              problem->notes);
      },
      py::arg("scenario"), py::arg("file"), py::arg("text"), py::arg("name"), py::arg("directory"),
      py::arg("controller"), py::arg("metric"), py::arg("bounds"), py::arg("constraints"), py::arg("aggregate"),
      py::arg("algorithm"), py::arg("max_evaluations"), py::arg("seed"), py::arg("jobs"), py::arg("lanes"),
      py::arg("allow_long"));

  m.def(
      "_manoeuvre",
      [](const std::optional<std::filesystem::path>& path, const std::string& text, const std::string& file,
         const std::vector<std::string>& overrides, const std::string& trial, double rudder, double yaw_moment,
         double heading, const std::vector<std::string>& steps, double execute_at, double duration, bool allow_long) {
        // The options and defaults of `trackline manoeuvre` (study/manoeuvre_summary.hpp);
        // manoeuvre.json's summary and manoeuvre.csv's columns from the same code.
        const Scenario scenario = vessel_scenario(path, text, file, overrides);
        io::ManoeuvreOptions options;
        const std::optional<ManoeuvreType> type = parse_spelling<ManoeuvreType>(trial);
        if (!type)
          throw ParameterError("trial", "'" + trial + "' is not a trial: turning-circle, zigzag or heading-steps");
        options.type = *type;
        options.rudder_deg = rudder;
        options.yaw_moment = yaw_moment;
        options.heading_deg = heading;
        options.steps = steps;
        options.execute_time = execute_at;
        options.duration = duration;
        const YawInput& input = scenario.vessel.yaw_input();
        const ManoeuvreParams params = io::manoeuvre_params(options, input, scenario.vessel.type, scenario.initial.psi);
        Scenario timed = scenario;
        timed.simulation.duration = params.duration;
        check_python_cost(io::estimate_run(timed, {true, double(sizeof(ManoeuvreSample)), false, true}, true),
                          "manoeuvre", allow_long);
        std::string summary, csv;
        interruptible([&] {
          py::gil_scoped_release release;
          validate_manoeuvre(scenario, params);
          const ManoeuvreResult result = run_manoeuvre(scenario, params);
          summary = io::json_text(io::manoeuvre_summary(scenario, params, result));
          csv = io::manoeuvre_csv(result.samples, scenario.record_every(), input, params.type);
        });
        // The CSV's numbers read back (its text round-trips them): the arrays are the file's.
        const std::vector<std::string> columns = io::manoeuvre_columns(input, params.type);
        const char* p = csv.data() + csv.find('\n') + 1;
        const char* end = csv.data() + csv.size();
        const auto rows = static_cast<std::size_t>(std::count(p, end, '\n'));
        py::array_t<double> table({columns.size(), rows});
        double* out = table.mutable_data();
        for (std::size_t row = 0; row < rows; ++row)
          for (std::size_t c = 0; c < columns.size(); ++c) {
            const std::from_chars_result r = std::from_chars(p, end, out[c * rows + row]);
            if (r.ec != std::errc()) throw std::logic_error("manoeuvre row does not read back");
            p = r.ptr + 1;
          }
        return py::make_tuple(summary, table, columns);
      },
      py::arg("path"), py::arg("text"), py::arg("file"), py::arg("overrides"), py::arg("trial"), py::arg("rudder"),
      py::arg("yaw_moment"), py::arg("heading"), py::arg("steps"), py::arg("execute_at"), py::arg("duration"),
      py::arg("allow_long") = false);

  m.def(
      "_identify",
      [](const std::optional<std::filesystem::path>& path, const std::string& text, const std::string& file,
         const std::vector<std::string>& overrides, const std::string& manoeuvre, std::optional<double> sample_time,
         double duration, bool allow_long) {
        // The trial, the fit and the YAML of `trackline identify` (study/identify_run.hpp).
        const Scenario scenario = vessel_scenario(path, text, file, overrides);
        const io::IdentifyTrial trial = io::identify_trial(scenario, manoeuvre, sample_time, duration);
        check_python_cost(io::identify_cost(scenario, trial), "identify", allow_long);
        std::string summary, yaml;
        interruptible([&] {
          py::gil_scoped_release release;
          const io::Identification identified = io::identify_nomoto(scenario, trial, path ? path->string() : file);
          summary = io::json_text(io::identification_json(identified, trial));
          yaml = identified.yaml;
        });
        return py::make_tuple(summary, yaml);
      },
      py::arg("path"), py::arg("text"), py::arg("file"), py::arg("overrides"), py::arg("manoeuvre"),
      py::arg("sample_time"), py::arg("duration"), py::arg("allow_long") = false);

  m.def(
      "_report",
      [](const std::filesystem::path& directory, const std::optional<std::filesystem::path>& out, bool no_figures) {
        std::filesystem::path file;
        std::vector<std::string> notes;
        {
          py::gil_scoped_release release;
          const io::WrittenReport written =
              io::write_report(directory, no_figures, out.value_or(std::filesystem::path{}));
          file = written.file;
          for (const io::ReportFigure& f : written.figures)
            if (f.svg.empty()) notes.push_back(f.name + ": no figure: " + f.note);
        }
        return py::make_tuple(file, notes);
      },
      py::arg("directory"), py::arg("out") = py::none(), py::arg("no_figures") = false);

  m.def(
      "_simulate",
      [](const PyScenario& s, bool allow_long, const py::object& controller) {
        // Validated once, when it was read (a Scenario is immutable in Python).
        const Validated<Scenario>& checked = s.loaded.validated();
        std::optional<PyExternal> external;
        if (!controller.is_none()) {
          external.emplace(controller);
          require_sampled_for_external(checked->controller.connection);
        }
        check_python_cost(io::estimate_run(*checked, {false, python_row_bytes(), false}), "simulate", allow_long);
        RawRun raw;
        interruptible([&] {
          py::gil_scoped_release release;
          if (external) {
            const io::RecordedRun run = io::simulate_recorded(checked, *external);
            raw = raw_run(*checked, run.result, run.samples, run.route, external->name());
          } else {
            raw = run_scenario(checked);
          }
        });
        return to_python(raw);
      },
      py::arg("scenario"), py::arg("allow_long") = false, py::arg("controller") = py::none());

  m.def(
      "_compare",
      [](const PyScenario& s, const py::list& controllers, std::optional<unsigned> jobs, bool allow_long) {
        // Registered names (str) and controllers written in Python, in the order given; the
        // names checked with the CLI's words, then every name against every other.
        std::vector<std::string> names;
        for (const py::handle item : controllers)
          if (py::isinstance<py::str>(item)) names.push_back(item.cast<std::string>());
        const std::vector<ControllerType> types =
            names.empty() && !controllers.empty() ? std::vector<ControllerType>{} : controller_list(names);
        std::deque<PyExternal> externals;  // stable addresses for the runs that refer to them
        std::vector<io::ComparedController> entries;
        std::size_t next_type = 0;
        if (controllers.empty()) {
          for (ControllerType t : types) entries.push_back({t, std::nullopt});
        } else {
          for (const py::handle item : controllers) {
            if (py::isinstance<py::str>(item)) {
              entries.push_back({types[next_type++], std::nullopt});
            } else {
              externals.emplace_back(py::reinterpret_borrow<py::object>(item));
              entries.push_back({ControllerType{}, io::external_run(externals.back())});
            }
          }
        }
        std::vector<io::ComparedRun> runs;
        {
          py::gil_scoped_release release;
          runs = io::plan_comparison(s.loaded.validated(), entries);  // every scenario checked before any run
        }
        io::RunCost cost;
        for (const io::ComparedRun& run : runs)
          cost += io::estimate_run(*run.scenario, {false, python_row_bytes(), false});
        check_python_cost(cost, "compare of " + std::to_string(runs.size()) + " controllers", allow_long);
        std::vector<RawRun> raws(runs.size());
        interruptible([&] {
          py::gil_scoped_release release;
          // The registered controllers on `jobs` threads; the calling thread only waits, polling
          // for signals as the progress callback.
          std::vector<io::ComparedRun> registered;
          for (io::ComparedRun& run : runs)
            if (!run.external) registered.push_back(std::move(run));
          io::run_comparison(registered, {job_count(jobs), true, {}, [](std::size_t) { python_stop(); }});
          // Those written in Python here, one after another: their calls take the GIL in turn
          // anyway, and this thread already has a Python thread state (a worker thread would
          // make and drop one at every call).
          std::size_t next_registered = 0, next_external = 0;
          for (std::size_t i = 0; i < runs.size(); ++i) {
            if (!runs[i].external) {
              runs[i] = std::move(registered[next_registered++]);
            } else {
              io::RecordedRun run = io::simulate_recorded(runs[i].scenario, externals[next_external++]);
              runs[i].result = run.result;
              runs[i].samples = std::move(run.samples);
              runs[i].route = std::move(run.route);
            }
            raws[i] = raw_run(*runs[i].scenario, runs[i].result, runs[i].samples, runs[i].route,
                              runs[i].external ? runs[i].name() : std::string());
          }
        });
        py::list out;
        for (std::size_t i = 0; i < runs.size(); ++i)
          out.append(py::make_tuple(runs[i].name(), runs[i].display_name(), to_python(raws[i])));
        return out;
      },
      py::arg("scenario"), py::arg("controllers"), py::arg("jobs") = py::none(), py::arg("allow_long") = false);

  m.def(
      "_sweep",
      [](const std::optional<std::filesystem::path>& file, const std::string& text, const std::string& name,
         const std::filesystem::path& directory, std::optional<unsigned> jobs, const std::string& lanes,
         bool allow_long) {
        const std::size_t lane_width = lanes_option(lanes, "sweep");
        std::vector<io::CaseRow> rows;
        std::string summary;
        std::vector<std::string> keys;
        std::vector<bool> numbers;
        std::optional<io::SweepSpec> spec;
        io::RunCost cost;
        {
          py::gil_scoped_release release;
          spec.emplace(file ? io::load_sweep_spec(*file) : io::parse_sweep_spec(text, name, directory));
          cost = io::estimate_sweep(*spec, io::Shard{});
        }
        check_python_cost(cost, "sweep", allow_long);
        interruptible([&] {
          py::gil_scoped_release release;
          // The calling thread only waits: it polls for signals as the progress callback.
          rows = io::run_sweep(
              *spec, io::Shard{}, job_count(jobs), [](const io::SweepProgress&) { python_stop(); }, lane_width);
          summary =
              io::json_text(io::sweep_summary(io::sweep_info(*spec, io::Shard{}, std::string(trackline::version)), rows));
          keys = spec->key_paths();
          for (const io::SweepParameter& p : spec->parameters) numbers.push_back(p.key.is_number());
        });
        py::list out;
        for (const io::CaseRow& row : rows) {
          py::list values;
          for (std::size_t i = 0; i < row.values.size(); ++i) {
            if (numbers[i]) {
              double v = 0.0;
              const std::string& cell = row.values[i];
              std::from_chars(cell.data(), cell.data() + cell.size(), v);
              values.append(v);
            } else {
              values.append(row.values[i]);
            }
          }
          py::list metrics;
          for (double v : row.metrics) metrics.append(v);
          out.append(py::make_tuple(row.case_index, std::string(to_string(row.controller)), values,
                                    std::string(io::to_string(row.status)), metrics, row.steps, row.reason));
        }
        return py::make_tuple(io::sweep_columns(keys, spec->yaw_input), keys, numbers, out, summary);
      },
      py::arg("file"), py::arg("text"), py::arg("name"), py::arg("directory"), py::arg("jobs") = py::none(),
      py::arg("lanes") = "auto", py::arg("allow_long") = false);

  m.def(
      "trajectory_columns",
      [](const std::string& vessel) {
        const std::optional<VesselType> type = parse_part<Vessels>(vessel);
        if (!type) throw py::value_error("trajectory_columns: no vessel type '" + vessel + "'");
        VesselParams params;
        params.type = *type;
        return io::trajectory_columns(params.yaw_input());
      },
      py::arg("vessel") = "nomoto",
      "The trajectory CSV's columns, in order, for a run of `vessel` (a vessel.type; docs/cli.md): its yaw-input "
      "columns carry its names (rudder_rad for the ships, yaw_moment_n_m for the Otter).");
  m.def("metric_names", [] { return std::vector<std::string>(io::sweep_metric_names.begin(), io::sweep_metric_names.end()); },
        "The metrics' names, in order (summary.json and cases.csv).");
  m.def(
      "controller_names",
      [] {
        std::vector<std::string> names;
        for (ControllerType t : all_controller_types) names.emplace_back(to_string(t));
        return names;
      },
      "The registered controllers' names, in registry order.");
  m.def(
      "defaults_yaml",
      [](const std::string& controller) { return io::defaults_yaml(controller_list({controller}).front()); },
      py::arg("controller") = "fdo-tlc", "A complete, commented default scenario (`trackline defaults`).");

  // ---- a real-time loop --------------------------------------------------------------------
  py::enum_<UpdateStatus>(m, "UpdateStatus", "How a sampled update() treated its measurement.")
      .value("ok", UpdateStatus::ok)
      .value("invalid_measurement", UpdateStatus::invalid_measurement)
      .value("numerical_fault", UpdateStatus::numerical_fault);

  py::class_<Measurement>(m, "Measurement", "What a path-following controller measures, relative to the path.")
      .def(py::init([](double cross_track, double heading, double yaw_rate, double curvature) {
             return Measurement{cross_track, heading, yaw_rate, curvature};
           }),
           py::arg("cross_track") = 0.0, py::arg("heading") = 0.0, py::arg("yaw_rate") = 0.0,
           py::arg("curvature") = 0.0)
      .def_readwrite("cross_track", &Measurement::cross_track,
                     "Signed cross-track error y [m], positive to starboard of the path's direction.")
      .def_readwrite("heading", &Measurement::heading, "Heading relative to the path tangent psi_e [rad].")
      .def_readwrite("yaw_rate", &Measurement::yaw_rate, "Yaw rate r [rad/s].")
      .def_readwrite("curvature", &Measurement::curvature, "Path curvature at the nearest point [1/m].")
      .def("__repr__", [](const Measurement& x) {
        return "Measurement(cross_track=" + format_number(x.cross_track) + ", heading=" + format_number(x.heading) +
               ", yaw_rate=" + format_number(x.yaw_rate) + ", curvature=" + format_number(x.curvature) + ")";
      });

  py::class_<ControllerInput>(
      m, "ControllerInput",
      "What a controller written in Python is given at each sample (docs/python.md, \"Your own controller\"): the "
      "errors the built-in controllers see, sensor noise and controller.output included, with the pose and path "
      "frame they come from. Read-only.")
      .def_readonly("time", &ControllerInput::time, "t [s] of the sample.")
      .def_readonly("cross_track", &ControllerInput::cross_track,
                    "Cross-track error y_e [m], positive to starboard of the path's direction.")
      .def_readonly("heading_error", &ControllerInput::heading_error,
                    "Heading error psi_e = ssa(psi - chi_p) [rad] (the course's with controller.output: course).")
      .def_readonly("yaw_rate", &ControllerInput::yaw_rate, "Yaw rate r [rad/s], sensed.")
      .def_readonly("along_track", &ControllerInput::along_track,
                    "Along-track position s [m] (from the active segment's start on a route).")
      .def_readonly("path_tangent", &ControllerInput::path_tangent, "Path tangent chi_p [rad], clockwise from north.")
      .def_readonly("curvature", &ControllerInput::curvature, "Path curvature kappa [1/m], positive to starboard.")
      .def_readonly("course", &ControllerInput::course, "Course over ground chi [rad].")
      .def_readonly("speed", &ControllerInput::speed, "Speed over ground U [m/s].")
      .def_readonly("x", &ControllerInput::x, "North position [m], sensed.")
      .def_readonly("y", &ControllerInput::y, "East position [m], sensed.")
      .def_readonly("heading", &ControllerInput::heading, "Heading psi [rad], sensed, not wrapped.")
      .def_readonly("applied_rudder", &ControllerInput::applied_rudder,
                    "The rudder applied over the sample period just past, its mean [rad] (after the limits; 0 at "
                    "the first sample; the yaw moment [N m] for the Otter).")
      .def_readonly("sample_time", &ControllerInput::sample_time, "T_s [s]: controller.sample_time.")
      .def_readonly("segment", &ControllerInput::segment, "The path's active segment (0 for a line or a circle).")
      .def_property_readonly("measurement", &ControllerInput::measurement,
                             "The Measurement a registered controller is given (for Controller.update).")
      .def("__repr__", [](const ControllerInput& in) {
        return "ControllerInput(time=" + format_number(in.time) + ", cross_track=" + format_number(in.cross_track) +
               ", heading_error=" + format_number(in.heading_error) + ", yaw_rate=" + format_number(in.yaw_rate) +
               ", segment=" + std::to_string(in.segment) + ")";
      });

  py::class_<ControlOutput>(m, "ControlOutput", "A controller's command and the signals worth logging.")
      .def_readonly("rudder", &ControlOutput::rudder, "Commanded rudder angle delta [rad].")
      .def_readonly("output_we", &ControlOutput::output_we, "Measured redefined output w_e [rad].")
      .def_readonly("nominal_we", &ControlOutput::nominal_we, "Nominal output from the SOLD [rad].")
      .def_readonly("disturbance_estimate", &ControlOutput::disturbance_estimate,
                    "eta_hat [rad/s^2]; 0 for plain TLC.")
      .def_readonly("status", &ControlOutput::status, "ok, invalid_measurement or numerical_fault.")
      .def("__repr__", [](const ControlOutput& o) {
        return "ControlOutput(rudder=" + format_number(o.rudder) + ", status=" +
               (o.status == UpdateStatus::ok                    ? std::string("ok")
                : o.status == UpdateStatus::invalid_measurement ? std::string("invalid_measurement")
                                                                : std::string("numerical_fault")) +
               ")";
      });

  py::class_<PyController>(m, "Controller",
                           "A registered controller in sampled mode (C++ Sampled<C>): call update() once per "
                           "sample of your loop. Copyable; reset() restarts it.")
      .def(py::init([](const std::string& type, std::optional<ControllerParams> params) {
             ControllerParams p = params ? *params : ControllerParams{};
             p.type = controller_list({type}).front();
             return PyController(p);
           }),
           py::arg("type"), py::arg("params") = py::none(),
           "Controller `type` (a registered name, e.g. 'fdo-tlc') with `params` (a ControllerParams; "
           "default: the library defaults). Raises ParameterError on invalid parameters.")
      .def_static(
          "from_params", [](const ControllerParams& p) { return PyController(p); }, py::arg("params"),
          "The controller of params.type with those parameters.")
      .def_static(
          "from_scenario",
          [](const PyScenario& s) { return PyController(s.loaded.scenario.resolved_controller()); },
          py::arg("scenario"), "The scenario's controller, with its resolved design model.")
      .def_property_readonly("type", [](const PyController& c) { return std::string(to_string(c.params.type)); })
      .def_property_readonly("display_name",
                             [](const PyController& c) { return std::string(display_name(c.params.type)); })
      .def_property_readonly(
          "params", [](const PyController& c) { return c.params; }, "A copy of the parameters.")
      .def("reset", [](PyController& c) { std::visit([](auto& s) { s.reset(); }, c.sampled); },
           "Forgets the state: the next valid measurement starts it again.")
      .def(
          "update",
          [](PyController& c, const Measurement& measurement, double dt, std::optional<double> applied) {
            return std::visit([&](auto& s) { return applied ? s.update(measurement, dt, *applied) : s.update(measurement, dt); },
                              c.sampled);
          },
          py::arg("measurement"), py::arg("dt"), py::arg("applied") = py::none(),
          "One sampled update at `measurement`, `dt` [s] after the previous one, with `applied` the rudder "
          "[rad] the steering machine applied over that interval (default: the last command). Returns a "
          "ControlOutput; a NaN/inf input is ignored (status invalid_measurement, last command held).")
      .def(
          "path_switched",
          [](PyController& c, const Measurement& before, const Measurement& after) {
            return std::visit([&](auto& s) { return s.path_switched(before, after); }, c.sampled);
          },
          py::arg("before"), py::arg("after"),
          "The path switched segment at the last sample: the command for the new frame (model.md M31).")
      .def("__copy__", [](const PyController& c) { return PyController(c); })
      .def("__deepcopy__", [](const PyController& c, const py::dict&) { return PyController(c); });
}
