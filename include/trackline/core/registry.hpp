#pragma once
/// @file
/// The registries' mechanism (docs/architecture.md, "Registries"): a `PartList<P...>` is the
/// one list of the parts of one kind (controllers, vessels, paths), and a `PartIndex<List>` a
/// run-time choice among them. What a part of each kind must declare is its kind's concept
/// (RegisteredController, RegisteredVessel, RegisteredPath); names, parsing, the variant, the
/// dispatch and the parameter sections follow from the list. Standard library only.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

namespace trackline {

namespace detail {
/// Called by PartList::visit for an index past the list's end, which every reader refuses
/// before a part is chosen (check_fields on the choice): reaching it is a bug, so the
/// process stops rather than run another part in its place.
[[noreturn]] inline void invalid_part_index() noexcept { std::abort(); }
}  // namespace detail

/// A list of part classes of one kind, in registry order. Each part P names itself by
/// `P::name`, its scenario spelling.
template <class... P>
struct PartList {
  static_assert(sizeof...(P) > 0, "a registry lists at least one part");
  static_assert(sizeof...(P) < 256, "PartIndex holds an 8-bit index");
  static constexpr std::size_t size = sizeof...(P);
  /// One of the parts, chosen at run time.
  using Variant = std::variant<P...>;
  /// Each part's Params, in registry order (the members of a scenario section).
  using ParamsTuple = std::tuple<typename P::Params...>;
  template <std::size_t I>
  using At = std::tuple_element_t<I, std::tuple<P...>>;

  /// The scenario spellings, in registry order.
  static constexpr std::array<std::string_view, size> names{std::string_view(P::name)...};

  /// The position of D in the list (a compile error if D is not in it).
  template <class D>
  static constexpr std::size_t index_of() noexcept {
    static_assert((std::is_same_v<P, D> || ...), "not a registered part of this kind");
    std::size_t i = 0;
    (void)((std::is_same_v<P, D> ? true : (++i, false)) || ...);
    return i;
  }

  /// Calls `f(std::type_identity<Part>{})` for each part, in registry order.
  template <class F>
  static constexpr void for_each(F&& f) {
    (f(std::type_identity<P>{}), ...);
  }

  /// Calls `f(std::type_identity<At<index>>{})` and returns what it returns (the same type for
  /// every part). `index` must be < size: past the end the process aborts (no part runs in
  /// the place of another).
  template <class F>
  static constexpr decltype(auto) visit(std::size_t index, F&& f) {
    return visit_from<0>(index, std::forward<F>(f));
  }

 private:
  template <std::size_t I, class F>
  static constexpr decltype(auto) visit_from(std::size_t index, F&& f) {
    if (index == I) return f(std::type_identity<At<I>>{});
    if constexpr (I + 1 < size)
      return visit_from<I + 1>(index, std::forward<F>(f));
    else
      detail::invalid_part_index();
  }
};

/// Which part of `List`: an index into it, scoped, never an int. The scenario's `vessel.type`
/// and `path.type` (ControllerType, control/controller.hpp, is the controllers' own class with
/// the paper's controllers by name).
template <class List>
class PartIndex {
 public:
  using Registry = List;
  /// Part `index` of the list; a field table's choice refuses an index past its end.
  constexpr explicit PartIndex(std::size_t index = 0) noexcept : index_(static_cast<std::uint8_t>(index)) {}
  [[nodiscard]] constexpr std::size_t index() const noexcept { return index_; }
  friend constexpr bool operator==(PartIndex, PartIndex) noexcept = default;

  /// The index of part P.
  template <class P>
  [[nodiscard]] static constexpr PartIndex of() noexcept {
    return PartIndex(List::template index_of<P>());
  }

 private:
  std::uint8_t index_;
};

/// Every part of `List`, in registry order (the choices of its `type` key).
template <class List>
inline constexpr auto all_parts = []<std::size_t... I>(std::index_sequence<I...>) {
  return std::array<PartIndex<List>, sizeof...(I)>{PartIndex<List>{I}...};
}(std::make_index_sequence<List::size>{});

/// The scenario spelling of a part ("mariner", "waypoints"); "unknown" past the list's end.
template <class List>
[[nodiscard]] constexpr std::string_view to_string(PartIndex<List> part) noexcept {
  return part.index() < List::size ? List::names[part.index()] : std::string_view("unknown");
}

/// The part spelled `name`; nullopt if no part of `List` has that name.
template <class List>
[[nodiscard]] constexpr std::optional<PartIndex<List>> parse_part(std::string_view name) noexcept {
  for (std::size_t i = 0; i < List::size; ++i)
    if (List::names[i] == name) return PartIndex<List>(i);
  return std::nullopt;
}

/// The Params of part P in a section's tuple of every part's Params (PartList::ParamsTuple).
template <class List, class P, class Tuple>
[[nodiscard]] constexpr auto& params_of(Tuple& all) noexcept {
  return std::get<List::template index_of<P>()>(all);
}

}  // namespace trackline
