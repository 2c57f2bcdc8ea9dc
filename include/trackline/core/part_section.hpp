#pragma once
/// @file
/// A scenario section that chooses one part of a registry (docs/architecture.md,
/// "Registries"): `vessel` (VesselParams) and `path` (PathParams) are each a `type` key and
/// the Params of every registered part, so that a value of a part not chosen is still read,
/// written, defaulted and checked. What the two sections share is written here once: the
/// access to one part's Params, the dispatch on `type`, and the field table's rows.

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "trackline/core/fields.hpp"
#include "trackline/core/registry.hpp"

namespace trackline {

/// The shared half of a section struct `Section` over the parts of `List`: Section derives
/// from it (no data of its own) and has the members
///   PartIndex<List> type;              // which part (`type` key)
///   typename List::ParamsTuple parameters;  // each part's Params, in registry order
template <class Section, class List>
struct PartSection {
  using Registry = List;

  /// The parameters of part P.
  template <class P>
  [[nodiscard]] typename P::Params& of() noexcept {
    return params_of<List, P>(static_cast<Section&>(*this).parameters);
  }
  template <class P>
  [[nodiscard]] const typename P::Params& of() const noexcept {
    return params_of<List, P>(static_cast<const Section&>(*this).parameters);
  }

  /// Calls `f(std::type_identity<P>{})` for the part class P of `type`, which must be valid.
  template <class F>
  decltype(auto) visit_type(F&& f) const {
    return List::visit(static_cast<const Section&>(*this).type.index(), std::forward<F>(f));
  }
};

namespace detail {
/// The field of part I's Params in `Section`: a section under the part's own key when it
/// declares one (`P::section`, a FieldDoc with a key: `vessel.mariner.speed`), else its keys
/// at the section's top level (`vessel.K`, `path.points`).
template <class Section, class List, std::size_t I>
[[nodiscard]] constexpr auto part_params_field() noexcept {
  using P = typename List::template At<I>;
  using Params = typename P::Params;
  constexpr auto ref = [](Section& s) noexcept -> Params& { return std::get<I>(s.parameters); };
  constexpr auto read = [](const Section& s) noexcept -> const Params& { return std::get<I>(s.parameters); };
  if constexpr (requires { P::section; }) {
    if constexpr (!FieldDoc(P::section).key.empty())
      return SectionField<Section, Params>{FieldDoc(P::section), {}, {}, ref, read};
    else
      return EmbeddedFields<Section, Params>{ref, read};
  } else {
    return EmbeddedFields<Section, Params>{ref, read};
  }
}
}  // namespace detail

/// The field table of `Section` (core/fields.hpp): its `type` key (described by `type_doc`),
/// then each registered part's Params in registry order.
template <class Section>
[[nodiscard]] constexpr auto part_section_fields(FieldDoc type_doc) noexcept {
  using List = typename Section::Registry;
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    return std::tuple{choice<all_parts<List>, &Section::type>(type_doc),
                      detail::part_params_field<Section, List, I>()...};
  }(std::make_index_sequence<List::size>{});
}

}  // namespace trackline
