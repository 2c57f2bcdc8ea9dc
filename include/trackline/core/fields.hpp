#pragma once
/// @file
/// Parameter field lists: each params struct describes its fields once, in file order, as a
/// table found by argument-dependent lookup, `fields(std::type_identity<S>)` (declared beside
/// the struct). A field carries its scenario key, unit, valid range, one-line doc and the
/// source of its default; the default itself is the default-constructed struct's value. The
/// tables drive validation (`check_fields`), the docs tables (core/fields_markdown.hpp, checked
/// against docs/scenario-format.md by tests/unit/test_fields.cpp) and, through `for_each_field`
/// and `with_field`, the scenario reader and writer. Standard library only; the tables are
/// constexpr and nothing here allocates except on the throwing path.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <source_location>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace trackline {

// ---- the rule of a number -----------------------------------------------------------------

/// One end of a Range: the number, whether the number itself is allowed (closed, `[1` or
/// `15]`) or not (open, `(0`), and, when a symbol reads better than digits ("π/2", "2^53"),
/// the symbol the messages and docs print instead of the number. Stated once, in the table.
struct Bound {
  double value = 0.0;
  bool closed = true;
  std::string_view symbol{};
};

/// The valid range of a number, stated once in its field's table: what validation accepts
/// (contains()), what a refusal says (rule(), message()) and what the docs and the Python
/// docstrings print (docs()) all come from it, so that no bound is written twice.
///
/// A range is a kind (finite; finite and != 0; > 0 with +inf meaning "no limit") and, for
/// the finite kind, an optional lower and an optional upper Bound, each open or closed:
///
///     Range::positive()                      (0, inf)    "must be finite and > 0"
///     Range::nonnegative().at_most(10)       [0, 10]     "must be finite and >= 0 and <= 10"
///     Range::positive().at_most(pi/2, "π/2") (0, π/2]    "must be finite and > 0 and <= π/2"
///     Range::at_least(1e-3)                  [0.001, inf) "must be finite and >= 0.001"
///     Range::between(1, 15)                  [1, 15]     docs: "finite, in [1, 15]"
///     Range::whole_between(0, 1000)          0, 1, ..., 1000 "must be a whole number >= 0 and <= 1000"
///     Range::between(1, 15).or_zero()        {0} u [1, 15] (0 a sentinel: "automatic")
///     Range::positive().at_most(pi/2, "π/2").or_infinite()  (0, π/2] u {inf} (inf: "no limit")
///
/// The messages compare with each bound (no comma, no bracket: a refusal lands in CSV cells
/// and shell command lines); the docs write the interval.
///
/// `reason_if_negative`, `reason_if_below` and `reason_if_above`, if given, say why a value
/// below zero, below the lower bound or above the upper bound is refused; message() appends
/// the first that applies in parentheses. Rules
/// that involve another field (|K/T|, spacing <= 16 width) are not ranges: their owner's
/// validate() states each once, as a named rule. contains() is constexpr, noexcept and cheap
/// (the tables are checked at every construction); rule(), docs() and message() build strings
/// and are for the throwing path and for tools.
struct Range {
  enum class Kind : std::uint8_t {
    finite,                ///< finite, within the bounds
    nonzero,               ///< finite and != 0 (no bounds)
    positive_or_infinite,  ///< > 0, +inf allowed (no limit); NaN refused (no bounds)
  };
  Kind kind = Kind::finite;
  bool has_lower = false;
  bool has_upper = false;
  bool whole = false;         ///< an integer (every bound then closed)
  bool zero_allowed = false;  ///< 0 accepted besides the bounds (a sentinel such as "automatic")
  bool infinite_allowed = false;  ///< +inf accepted besides the bounds ("no limit")
  Bound lower{};
  Bound upper{};
  std::string_view reason_if_negative{};
  std::string_view reason_if_below{};
  std::string_view reason_if_above{};

  [[nodiscard]] static constexpr Range finite() noexcept { return {}; }
  /// > 0.
  [[nodiscard]] static constexpr Range positive(std::string_view reason_if_negative = {}) noexcept {
    return above(0.0).because_negative(reason_if_negative);
  }
  /// >= 0.
  [[nodiscard]] static constexpr Range nonnegative(std::string_view reason_if_negative = {}) noexcept {
    return at_least(0.0).because_negative(reason_if_negative);
  }
  /// >= `value`.
  [[nodiscard]] static constexpr Range at_least(double value, std::string_view symbol = {}) noexcept {
    Range r;
    r.has_lower = true;
    r.lower = {value, true, symbol};
    return r;
  }
  /// > `value`.
  [[nodiscard]] static constexpr Range above(double value, std::string_view symbol = {}) noexcept {
    Range r;
    r.has_lower = true;
    r.lower = {value, false, symbol};
    return r;
  }
  /// In [low, high].
  [[nodiscard]] static constexpr Range between(double low, double high) noexcept { return at_least(low).at_most(high); }
  /// An integer in [low, high].
  [[nodiscard]] static constexpr Range whole_between(double low, double high, std::string_view high_symbol = {}) noexcept {
    Range r = at_least(low).at_most(high, high_symbol);
    r.whole = true;
    return r;
  }
  [[nodiscard]] static constexpr Range nonzero() noexcept { return {Kind::nonzero}; }
  [[nodiscard]] static constexpr Range positive_or_infinite() noexcept { return {Kind::positive_or_infinite}; }

  /// This range, with the closed upper bound `value` (spelled `symbol` if given).
  [[nodiscard]] constexpr Range at_most(double value, std::string_view symbol = {}) const noexcept {
    Range r = *this;
    r.has_upper = true;
    r.upper = {value, true, symbol};
    return r;
  }
  /// This range, with the open upper bound `value`.
  [[nodiscard]] constexpr Range below(double value, std::string_view symbol = {}) const noexcept {
    Range r = *this;
    r.has_upper = true;
    r.upper = {value, false, symbol};
    return r;
  }
  /// This range, with 0 accepted too.
  [[nodiscard]] constexpr Range or_zero() const noexcept {
    Range r = *this;
    r.zero_allowed = true;
    return r;
  }
  /// This range, with +inf accepted too ("no limit": a bound whose finite values are bounded).
  [[nodiscard]] constexpr Range or_infinite() const noexcept {
    Range r = *this;
    r.infinite_allowed = true;
    return r;
  }
  /// True when +inf is valid ("no limit"): positive_or_infinite() or or_infinite().
  [[nodiscard]] constexpr bool allows_infinity() const noexcept {
    return kind == Kind::positive_or_infinite || infinite_allowed;
  }
  /// This range, with the reason a value below zero is refused.
  [[nodiscard]] constexpr Range because_negative(std::string_view reason) const noexcept {
    Range r = *this;
    r.reason_if_negative = reason;
    return r;
  }
  /// This range, with the reason a value below the lower bound is refused.
  [[nodiscard]] constexpr Range because_below(std::string_view reason) const noexcept {
    Range r = *this;
    r.reason_if_below = reason;
    return r;
  }
  /// This range, with the reason a value outside either bound is refused.
  [[nodiscard]] constexpr Range because_outside(std::string_view reason) const noexcept {
    return because_below(reason).because_above(reason);
  }
  /// This range, with the reason a value above the upper bound is refused.
  [[nodiscard]] constexpr Range because_above(std::string_view reason) const noexcept {
    Range r = *this;
    r.reason_if_above = reason;
    return r;
  }

  /// True when `value` is below the lower bound (false without one; false for NaN).
  [[nodiscard]] constexpr bool below_lower(double value) const noexcept {
    return has_lower && (lower.closed ? value < lower.value : value <= lower.value);
  }
  /// True when `value` is above the upper bound (false without one; false for NaN).
  [[nodiscard]] constexpr bool above_upper(double value) const noexcept {
    return has_upper && (upper.closed ? value > upper.value : value >= upper.value);
  }

  /// True when `value` satisfies the rule (a constant expression also for NaN and inf).
  [[nodiscard]] constexpr bool contains(double value) const noexcept {
    constexpr double max = std::numeric_limits<double>::max();
    const bool finite = -max <= value && value <= max;  // false for NaN
    switch (kind) {
      case Kind::finite: break;
      case Kind::nonzero: return finite && value != 0.0;
      case Kind::positive_or_infinite: return value > 0.0;
    }
    if (infinite_allowed && value > max) return true;
    if (!finite) return false;
    if (zero_allowed && value == 0.0) return true;
    if (below_lower(value) || above_upper(value)) return false;
    return !whole || is_whole(value);
  }

  /// The rule as error messages state it: "must be finite and > 0", "must be finite and >= 1
  /// and <= 15", "must be a whole number >= 0 and <= 2^53".
  [[nodiscard]] std::string rule() const;

  /// The rule as the docs tables state it: "finite, > 0", "finite, in [1, 15]" (UTF-8).
  [[nodiscard]] std::string docs() const;

  /// rule(), then " `unit`" when a bound is a nonzero number and `unit` is one ("m/s", not
  /// "–"), then " (reason)": reason_if_negative when `value` < 0, else reason_if_below when
  /// it is below the lower bound, else reason_if_above when above the upper, if given.
  [[nodiscard]] std::string message(double value, std::string_view unit = {}) const;

 private:
  /// An integer (|value| < 2^63; larger doubles are all integers).
  [[nodiscard]] static constexpr bool is_whole(double value) noexcept {
    constexpr double two_to_62 = 4611686018427387904.0;
    if (!(value > -two_to_62 && value < two_to_62)) return true;
    return static_cast<double>(static_cast<std::int64_t>(value)) == value;
  }
};

/// The range of a signed angle that names a direction, a heading or a phase [rad]: |value|
/// <= 2π. A larger magnitude is no angle anyone means in radians (90 is degrees: `90 deg`,
/// core/quantity.hpp), so the reader refuses it and suggests the degrees.
inline constexpr Range signed_angle_range = Range::at_least(-2.0 * std::numbers::pi, "-2π")
                                                .at_most(2.0 * std::numbers::pi, "2π")
                                                .because_outside("more than a full turn");
/// The range of an angle's spread (a standard deviation) [rad]: in [0, 2π], for the same
/// reason as signed_angle_range.
inline constexpr Range angle_spread_range =
    Range::nonnegative().at_most(2.0 * std::numbers::pi, "2π").because_above("more than a full turn");

/// The text of a bound as rule(), docs() and message() print it: its symbol, or the number
/// as format_number writes it ("0.001", "10000"). What a test compares a refusal with.
[[nodiscard]] std::string bound_text(const Bound& bound);

// ---- field kinds --------------------------------------------------------------------------

/// Everything a table says about a number, apart from where it lives.
struct NumberInfo {
  std::string_view key{};     ///< scenario key, e.g. "K" (vessel.K); in a row, left empty: the member's name
  std::string_view unit{};    ///< SI unit as the docs write it ("1/s", "rad/s\u00b2", "\u2013" for none)
  Range range{};              ///< the valid values
  std::string_view doc{};     ///< one line: what the value is
  std::string_view source{};  ///< where the default comes from (paper equation, section, "library")
  /// Rules beyond `range` (cross-field rules) as the docs table appends them to range.docs(),
  /// e.g. "; 1/R finite". Text only: validate() enforces them.
  std::string_view extra_rule{};

  /// The rule as the docs tables and the Python docstrings print it: range.docs(), then
  /// `extra_rule` (UTF-8). Which units a value may carry follows from `unit`
  /// (core/quantity.hpp), not from a rule.
  [[nodiscard]] std::string docs_rule() const;
};

/// Key, doc and source of a field that is not a number.
struct FieldDoc {
  std::string_view key{};
  std::string_view doc{};
  std::string_view source{};
};

/// A double member of S, possibly nested (TlcParams.sold.time_constant is the key
/// "sold_time_constant" of TlcParams).
template <class S>
struct NumberField : NumberInfo {
  using Struct = S;
  double& (*ref)(S&) noexcept;
  double (*read)(const S&) noexcept;
  [[nodiscard]] constexpr double get(const S& s) const noexcept { return read(s); }
  constexpr void set(S& s, double value) const noexcept { ref(s) = value; }
};

/// An enumeration (or enumeration-like class) member of S spelled by names: `values` lists
/// the valid ones in docs order, `name` spells each (the scenario file's spelling).
template <class S, class E>
struct ChoiceField : FieldDoc {
  using Struct = S;
  using Value = E;
  std::span<const E> values;
  std::string_view (*name)(E) noexcept;
  E& (*ref)(S&) noexcept;
  E (*read)(const S&) noexcept;
  [[nodiscard]] constexpr E get(const S& s) const noexcept { return read(s); }
  constexpr void set(S& s, E value) const noexcept { ref(s) = value; }
  [[nodiscard]] constexpr bool contains(E value) const noexcept {
    for (const E& v : values)
      if (v == value) return true;
    return false;
  }
};

/// A nested struct T of S with its own table, under its own key (`controller.ndo`). When
/// `summary_rule` is set, the docs show the section as one row (unit "mapping", default
/// `summary_default`, rule `summary_rule`) instead of a row per field (controller.model).
template <class S, class T>
struct SectionField : FieldDoc {
  using Struct = S;
  using Value = T;
  std::string_view summary_default{};
  std::string_view summary_rule{};
  T& (*ref)(S&) noexcept;
  const T& (*read)(const S&) noexcept;
  [[nodiscard]] constexpr const T& get(const S& s) const noexcept { return read(s); }
};

/// A nested struct T of S whose fields are keys of S itself (ControllerParams.tlc: `controller.k`).
template <class S, class T>
struct EmbeddedFields {
  using Struct = S;
  using Value = T;
  T& (*ref)(S&) noexcept;
  const T& (*read)(const S&) noexcept;
  [[nodiscard]] constexpr const T& get(const S& s) const noexcept { return read(s); }
};

/// A std::vector<T> member of S, each item described by T's table (`disturbance.sine[i]`).
template <class S, class T>
struct ListField : FieldDoc {
  using Struct = S;
  using Item = T;
  std::vector<T>& (*ref)(S&) noexcept;
  const std::vector<T>& (*read)(const S&) noexcept;
  [[nodiscard]] constexpr const std::vector<T>& get(const S& s) const noexcept { return read(s); }
};

/// A point [x, y] (std::array<double, 2>) or a list of points (std::vector of them) of S,
/// written as YAML flow sequences `[x, y]` and `[[x, y], ...]` (`path.center`,
/// `path.points`). The table checks that every coordinate is finite; the owner's validate()
/// the rest (how many points, their spacing).
template <class S, class T>
struct CoordinatesField : FieldDoc {
  using Struct = S;
  using Value = T;
  static constexpr bool is_list = !std::is_same_v<T, std::array<double, 2>>;
  std::string_view unit{};  ///< of each coordinate
  T& (*ref)(S&) noexcept;
  const T& (*read)(const S&) noexcept;
  [[nodiscard]] constexpr const T& get(const S& s) const noexcept { return read(s); }
};

/// A free-text std::string member of S (`name`).
template <class S>
struct TextField : FieldDoc {
  using Struct = S;
  std::string& (*ref)(S&) noexcept;
  const std::string& (*read)(const S&) noexcept;
  [[nodiscard]] constexpr const std::string& get(const S& s) const noexcept { return read(s); }
};

namespace detail {
template <class M>
struct member_pointer;
template <class V, class C>
struct member_pointer<V C::*> {
  using owner = C;
};
template <auto... M>
struct first_owner;
template <auto First, auto... Rest>
struct first_owner<First, Rest...> {
  using type = typename member_pointer<decltype(First)>::owner;
};
/// The struct the first of the member pointers M... belongs to.
template <auto... M>
using owner_of = typename first_owner<M...>::type;
/// The type reached from S through the member pointers M...
template <class S, auto... M>
using reached = std::remove_cvref_t<decltype((std::declval<S&>() .* ... .* M))>;
}  // namespace detail

namespace detail {
/// The name of the data member M points to, as the compiler spells this function's template
/// argument: GCC "[with auto M = &ns::S::name; ...]", Clang "[M = &ns::S::name]". consteval, so
/// a compiler that spells it otherwise fails the build (below), never a run.
template <auto M>
consteval std::string_view member_name() noexcept {
  const std::string_view signature = std::source_location::current().function_name();
  const std::size_t start = signature.find("M = &");
  const std::string_view through = signature.substr(0, signature.find_first_of(";]", start));
  return through.substr(through.rfind("::") + 2);
}
consteval bool is_identifier(std::string_view name) noexcept {
  if (name.empty()) return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}
/// A row's key from its member pointers (the naming rule at the end of this header): the
/// member's name, or the names along a nested path joined by '_'.
template <auto... M>
struct member_key {
  static_assert((is_identifier(member_name<M>()) && ...), "this compiler spells member pointers unexpectedly");
  static constexpr auto characters = [] {
    std::array<char, (member_name<M>().size() + ...) + sizeof...(M) - 1> joined{};
    std::size_t at = 0;
    for (const std::string_view name : {member_name<M>()...}) {
      if (at != 0) joined[at++] = '_';
      for (const char c : name) joined[at++] = c;
    }
    return joined;
  }();
  static constexpr std::string_view value{characters.data(), characters.size()};
};
/// `doc` with its key, derived from M... where the row states none.
template <class Info, auto... M>
[[nodiscard]] constexpr Info keyed(Info doc) noexcept {
  if (doc.key.empty()) doc.key = member_key<M...>::value;
  return doc;
}
}  // namespace detail

/// The double reached through the member pointers M... (nested members allowed). The key is
/// `info.key` or, where that is empty, derived from M... (the naming rule).
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr NumberField<S> number(NumberInfo info) noexcept {
  static_assert(std::is_same_v<detail::reached<S, M...>, double>);
  info = detail::keyed<NumberInfo, M...>(info);
  return {info, [](S& s) noexcept -> double& { return (s .* ... .* M); },
          [](const S& s) noexcept -> double { return (s .* ... .* M); }};
}

/// The enumeration reached through M..., valid values and docs order from `Values` (an array),
/// spelled by `to_string` (found by argument-dependent lookup).
template <const auto& Values, auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto choice(FieldDoc doc) noexcept {
  using E = detail::reached<S, M...>;
  return ChoiceField<S, E>{detail::keyed<FieldDoc, M...>(doc), std::span<const E>(Values),
                           [](E e) noexcept -> std::string_view { return to_string(e); },
                           [](S& s) noexcept -> E& { return (s.*....*M); },
                           [](const S& s) noexcept -> E { return (s.*....*M); }};
}

/// The nested struct reached through M..., under its own key.
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto section(FieldDoc doc, std::string_view summary_default = {},
                                     std::string_view summary_rule = {}) noexcept {
  using T = detail::reached<S, M...>;
  return SectionField<S, T>{detail::keyed<FieldDoc, M...>(doc), summary_default, summary_rule,
                            [](S& s) noexcept -> T& { return (s.*....*M); },
                            [](const S& s) noexcept -> const T& { return (s.*....*M); }};
}

/// The nested struct reached through M..., its keys at this level.
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto embed() noexcept {
  using T = detail::reached<S, M...>;
  return EmbeddedFields<S, T>{[](S& s) noexcept -> T& { return (s .* ... .* M); },
                              [](const S& s) noexcept -> const T& { return (s .* ... .* M); }};
}

/// The std::vector reached through M...
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto list(FieldDoc doc) noexcept {
  using V = detail::reached<S, M...>;
  using T = typename V::value_type;
  return ListField<S, T>{detail::keyed<FieldDoc, M...>(doc), [](S& s) noexcept -> V& { return (s.*....*M); },
                         [](const S& s) noexcept -> const V& { return (s.*....*M); }};
}

/// The point or list of points reached through M..., with the coordinates' unit.
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto coordinates(FieldDoc doc, std::string_view unit) noexcept {
  using T = detail::reached<S, M...>;
  static_assert(std::is_same_v<T, std::array<double, 2>> || std::is_same_v<T, std::vector<std::array<double, 2>>>);
  return CoordinatesField<S, T>{detail::keyed<FieldDoc, M...>(doc), unit,
                                [](S& s) noexcept -> T& { return (s.*....*M); },
                                [](const S& s) noexcept -> const T& { return (s.*....*M); }};
}

/// The std::string reached through M...
template <auto... M, class S = detail::owner_of<M...>>
[[nodiscard]] constexpr auto text(FieldDoc doc) noexcept {
  return TextField<S>{detail::keyed<FieldDoc, M...>(doc), [](S& s) noexcept -> std::string& { return (s.*....*M); },
                      [](const S& s) noexcept -> const std::string& { return (s.*....*M); }};
}

// ---- the tables -----------------------------------------------------------------------------

/// A struct with a field table: `fields(std::type_identity<S>{})` returns a std::tuple of the
/// field kinds above, in file order.
template <class S>
concept Described = requires { fields(std::type_identity<S>{}); };

/// S's table (a std::tuple of fields, in file order).
template <Described S>
[[nodiscard]] constexpr auto fields_of() noexcept {
  return fields(std::type_identity<S>{});
}

namespace detail {
/// True when the field F is of the kind `Kind` (NumberField, SectionField, ...), i.e. a
/// `Kind<...>`: what code that treats each kind of field apart dispatches on.
template <class F, template <class...> class Kind>
inline constexpr bool is_a = false;
template <template <class...> class Kind, class... A>
inline constexpr bool is_a<Kind<A...>, Kind> = true;

/// The member `field` designates in `object`, const if `object` is.
template <class F, class O>
constexpr decltype(auto) member(const F& field, O& object) noexcept {
  if constexpr (std::is_const_v<O>)
    return field.get(object);
  else
    return field.ref(object);
}
}  // namespace detail

/// Calls `f(field, owner)` for every keyed field of `object`'s table in file order, with the
/// fields of embedded structs spliced in (so `owner` is `object` or the embedded member it
/// belongs to, with `object`'s constness). The view of a scenario section's keys.
template <class S, class F>
  requires Described<std::remove_cvref_t<S>>
constexpr void for_each_field(S&& object, F&& f) {
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& one) {
              if constexpr (detail::is_a<std::remove_cvref_t<decltype(one)>, EmbeddedFields>) {
                auto& inner = detail::member(one, object);
                for_each_field(inner, f);
              } else {
                f(one, object);
              }
            }(field),
            ...);
      },
      fields_of<std::remove_cvref_t<S>>());
}

/// Calls `f(field, owner)` for the field of `object` keyed `key` (as for_each_field); false
/// if there is none.
template <class S, class F>
  requires Described<std::remove_cvref_t<S>>
constexpr bool with_field(S&& object, std::string_view key, F&& f) {
  bool found = false;
  for_each_field(object, [&](const auto& field, auto& owner) {
    if (!found && field.key == key) {
      found = true;
      f(field, owner);
    }
  });
  return found;
}

namespace detail {
/// `head` split into a key and an optional "[i]" index (`index` is npos without one, and
/// `ok` false for a malformed index).
struct PathHead {
  std::string_view key;
  std::size_t index = std::string_view::npos;
  bool ok = true;
};
constexpr PathHead split_head(std::string_view head) noexcept {
  const std::size_t open = head.find('[');
  if (open == std::string_view::npos) return {head};
  PathHead result{head.substr(0, open)};
  const std::string_view digits = head.substr(open + 1);
  if (digits.size() < 2 || digits.back() != ']') return {head, std::string_view::npos, false};
  std::size_t index = 0;
  for (const char c : digits.substr(0, digits.size() - 1)) {
    if (c < '0' || c > '9' || index > std::string_view::npos / 20) return {head, std::string_view::npos, false};
    index = 10 * index + static_cast<std::size_t>(c - '0');
  }
  result.index = index;
  return result;
}
}  // namespace detail

/// Calls `f(field, owner)` for the number field at the key path `path` below `object`
/// ("controller.fdo.beta", "disturbance.sine[1].amplitude": sections by key, list items by
/// [i]); false if the path names no number (unknown key, index past the list's end, a path
/// that stops at a section). Through `field.get(owner)` and `field.set(owner, v)` it reads
/// and writes the double.
template <class S, class F>
  requires Described<std::remove_cvref_t<S>>
constexpr bool with_number_at(S&& object, std::string_view path, F&& f) {
  const std::size_t dot = path.find('.');
  const detail::PathHead head = detail::split_head(path.substr(0, dot));
  const std::string_view rest = dot == std::string_view::npos ? std::string_view{} : path.substr(dot + 1);
  const bool indexed = head.index != std::string_view::npos;
  if (!head.ok || (dot != std::string_view::npos && rest.empty())) return false;
  bool found = false;
  for_each_field(object, [&](const auto& field, auto& owner) {
    using Field = std::remove_cvref_t<decltype(field)>;
    if (found || field.key != head.key) return;
    if constexpr (detail::is_a<Field, NumberField>) {
      if (rest.empty() && !indexed) {
        found = true;
        f(field, owner);
      }
    } else if constexpr (detail::is_a<Field, SectionField>) {
      if (!rest.empty() && !indexed) found = with_number_at(detail::member(field, owner), rest, f);
    } else if constexpr (detail::is_a<Field, ListField>) {
      auto& items = detail::member(field, owner);
      if (!rest.empty() && indexed && head.index < items.size()) found = with_number_at(items[head.index], rest, f);
    }
  });
  return found;
}

/// Calls `f(path, field, owner)` for every number below `object` in file order, `path` its
/// key path from `object` prefixed by `prefix` ("vessel.K", "disturbance.sine[0].phase";
/// list items as `object` holds them). Builds the paths, so it allocates: for tools and tests.
template <class S, class F>
  requires Described<std::remove_cvref_t<S>>
void for_each_number(S&& object, F&& f, const std::string& prefix = {}) {
  const auto path_of = [&](std::string_view key) {
    std::string path = prefix;
    if (!path.empty()) path += '.';
    path += key;
    return path;
  };
  for_each_field(object, [&](const auto& field, auto& owner) {
    using Field = std::remove_cvref_t<decltype(field)>;
    if constexpr (detail::is_a<Field, NumberField>) {
      f(path_of(field.key), field, owner);
    } else if constexpr (detail::is_a<Field, SectionField>) {
      for_each_number(detail::member(field, owner), f, path_of(field.key));
    } else if constexpr (detail::is_a<Field, ListField>) {
      auto& items = detail::member(field, owner);
      for (std::size_t i = 0; i < items.size(); ++i)
        for_each_number(items[i], f, path_of(field.key) + '[' + std::to_string(i) + ']');
    }
  });
}

/// Throws `ParameterError` naming `where`.`key` (or `where` alone when `key` is empty), the
/// value and `range.message(value, unit)`. Cold.
[[noreturn]] void throw_out_of_range(std::string_view where, std::string_view key, double value, const Range& range,
                                     std::string_view unit = {});

/// Throws `ParameterError` naming `where`.`key`[`index`] (no index when `index` is npos)
/// and the non-finite coordinate `value`. Cold.
[[noreturn]] void throw_not_finite_coordinate(std::string_view where, std::string_view key, std::size_t index, double value);

/// Throws `ParameterError` naming `where`.`key`, `value` and "must be a, b or c". Cold.
[[noreturn]] void throw_not_one_of(std::string_view where, std::string_view key, double value,
                                   std::span<const std::string_view> names);

/// The number a ChoiceField's error message shows for a value outside its list.
template <class E>
[[nodiscard]] constexpr double choice_number(E value) noexcept {
  if constexpr (std::is_enum_v<E>)
    return static_cast<double>(static_cast<std::underlying_type_t<E>>(value));
  else
    return static_cast<double>(value.index());
}

/// Checks the numbers and choices of S's own table against their ranges (not sections,
/// embedded structs or lists: those validate themselves, with their cross-field rules).
/// Throws `ParameterError` naming `where`.key on the first field, in file order, that is out
/// of range. Allocation-free unless it throws.
template <Described S>
void check_fields(const S& object, std::string_view where) {
  std::apply(
      [&](const auto&... field) {
        (
            [&](const auto& one) {
              using Field = std::remove_cvref_t<decltype(one)>;
              if constexpr (detail::is_a<Field, NumberField>) {
                const double value = one.get(object);
                if (!one.range.contains(value)) [[unlikely]]
                  throw_out_of_range(where, one.key, value, one.range, one.unit);
              } else if constexpr (detail::is_a<Field, CoordinatesField>) {
                const auto& value = one.get(object);
                if constexpr (Field::is_list) {
                  for (std::size_t i = 0; i < value.size(); ++i)
                    for (double c : value[i])
                      if (!std::isfinite(c)) [[unlikely]]
                        throw_not_finite_coordinate(where, one.key, i, c);
                } else {
                  for (double c : value)
                    if (!std::isfinite(c)) [[unlikely]]
                      throw_not_finite_coordinate(where, one.key, std::string_view::npos, c);
                }
              } else if constexpr (detail::is_a<Field, ChoiceField>) {
                const auto value = one.get(object);
                if (!one.contains(value)) [[unlikely]] {
                  std::vector<std::string_view> names;
                  for (const auto& v : one.values) names.push_back(one.name(v));
                  throw_not_one_of(where, one.key, choice_number(value), names);
                }
              }
            }(field),
            ...);
      },
      fields_of<S>());
}

/// A parameter struct with rules beyond its table (a cross-field rule, a section or list that
/// validates itself): it declares `void validate(const char* where) const`, which checks the
/// table too. A struct whose every rule is in its table declares nothing.
template <class P>
concept ValidatesItself = requires(const P& params, const char* where) { params.validate(where); };

/// The whole check of `params`, messages naming `where`.key: P::validate(where) when P
/// declares one, else its table's (check_fields). What Validated<P> and the owners of
/// sections call. Allocation-free unless it throws.
template <class P>
  requires ValidatesItself<P> || Described<P>
void validate_params(const P& params, const char* where) {
  if constexpr (ValidatesItself<P>)
    params.validate(where);
  else
    check_fields(params, where);
}

/// Checks one number against `info.range` under the full name `name` (a struct whose one
/// field is keyed in its parent, SoldParams). Allocation-free unless it throws.
inline void check_number(const NumberInfo& info, double value, std::string_view name) {
  if (!info.range.contains(value)) [[unlikely]]
    throw_out_of_range(name, {}, value, info.range, info.unit);
}

}  // namespace trackline

// ---- the naming rule ------------------------------------------------------------------------
//
// A field's C++ member is spelled as its scenario key, so that the keys of
// docs/scenario-format.md are the C++ names too (`controller.omega_n: 2` is
// `TlcParams{.omega_n = 2.0}`) and the Python attributes (python/src/module.cpp names each
// property by its key). The key of a row is its last member (`number<&TlcParams::omega_n>` is
// `omega_n`) or, for a key flattened from a nested struct, the member path joined by '_'
// (`number<&TlcParams::sold, &SoldParams::time_constant>` is `sold_time_constant`); an
// embedded struct's keys are its own members' (`embed<&MarinerParams::servo>` gives
// `max_rudder`, RudderServoParams::max_rudder). A row states no key: number<>() and the other
// row makers derive it from the member pointers (detail::member_key, from the compiler's
// spelling of the pointer, checked at compile time), so a key is written once, as the member.
// A NumberInfo kept apart from its row (SoldParams::time_constant_info, seed_info) states its
// key; tests/tools/check_field_names.py (ctest tools.field_names) checks those against the
// rule and refuses a row that states the key its member gives. (Written after the code so that
// a change of this text moves no line of the header.)
