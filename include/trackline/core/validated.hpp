#pragma once
/// @file
/// Parameters checked once, where they enter: `Validated<P>` holds a P that passed
/// P::validate(). A part's constructor taking a Validated<P> does not check again, so a
/// controller made from a validated ControllerParams (make_controller) or by its public
/// constructor (which validates) checks each rule once, not once per layer (issue 22).

#include <utility>

#include "trackline/core/fields.hpp"

namespace trackline {

template <class P>
class Validated;

namespace detail {
/// The key of Validated's unchecked constructor: for code that derives the Validated of a
/// part from a Validated whole whose validate() covers that part (controller.cpp,
/// fdo_tlc.cpp, ...). Not for callers: they get a Validated by validating.
struct PartOfValidated {
  explicit PartOfValidated() = default;
};
}  // namespace detail

template <class P>
class Validated {
 public:
  /// Checks `params` (P::validate() with its default key path).
  /// @throws ParameterError if they are invalid.
  explicit Validated(P params) : params_((params.validate(), std::move(params))) {}
  /// Checks `params` (validate_params: P::validate(where), or its table when that is all of
  /// its rules), messages naming `where`.key.
  /// @throws ParameterError if they are invalid.
  Validated(P params, const char* where) : params_((validate_params(params, where), std::move(params))) {}
  /// `params`, already checked as part of a validated whole: no check.
  Validated(detail::PartOfValidated, P params) noexcept(noexcept(P(std::move(params))))
      : params_(std::move(params)) {}

  [[nodiscard]] const P& get() const noexcept { return params_; }
  [[nodiscard]] const P& operator*() const noexcept { return params_; }
  [[nodiscard]] const P* operator->() const noexcept { return &params_; }

 private:
  P params_;
};

/// The Validated of `part` (a member or an assembly of `whole`'s members) for a `whole` that
/// was validated, when whole's validate() checks everything part's validate() does.
template <class P, class W>
[[nodiscard]] Validated<P> part_of(const Validated<W>& whole, P part) {
  (void)whole;  // the proof that the check was made; the value is `part`
  return Validated<P>(detail::PartOfValidated{}, std::move(part));
}

}  // namespace trackline
