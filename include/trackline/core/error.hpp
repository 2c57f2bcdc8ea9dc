#pragma once
/// @file
/// The one exception type for bad caller input, and the cold helpers that throw it.

#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trackline {

/// Thrown at construction or parse time when a parameter breaks a documented rule.
/// `where()` names the struct field or scenario key path (e.g. "NomotoParams.T").
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string where, std::string message);
  /// The struct field or key path the error is about.
  [[nodiscard]] const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

/// The shortest text that reads back as exactly `value` ("0.1", "1e-05", "inf", "nan").
[[nodiscard]] std::string format_number(double value);

/// `value` to `significant` significant digits, as printf's "%.*g" prints it ("0.1235",
/// "1.235e+05", "inf", "nan") but in every locale: for people (messages, reports, progress);
/// files use format_number's round-trip text.
[[nodiscard]] std::string format_short(double value, int significant);

/// `value` rounded down (towards -inf) to `significant` significant digits, then as
/// format_short: an upper bound printed in a message that is itself accepted. A value that
/// is not finite and > 0 is printed as format_number.
[[nodiscard]] std::string format_bound_down(double value, int significant);

/// `value` with `decimals` digits after the point, as printf's "%.*f" ("566.3"), in every
/// locale: the figures' and tables' labels.
[[nodiscard]] std::string format_fixed(double value, int decimals);

/// Throws `ParameterError` with the message "`where` = `value` `rule`".
[[noreturn]] void throw_parameter_error(std::string_view where, double value, std::string_view rule);

/// Throws unless `value` is finite and strictly positive.
void require_positive(double value, std::string_view where);
/// Throws unless `value` is finite and >= 0.
void require_nonnegative(double value, std::string_view where);
/// Throws unless `value` is finite.
void require_finite(double value, std::string_view where);
/// Throws unless `value` is finite and `value != 0`.
void require_nonzero(double value, std::string_view where);

/// A reservation of `rows` rows of `row_bytes` bytes (a recorded trajectory) that the machine
/// refused (std::bad_alloc, std::length_error): the scenario's size, not a bug, so a
/// ParameterError at `simulation.duration` saying what was too large (exit 65, as the cost
/// estimate's refusal), not "out of memory" (exit 70, for a bug).
[[noreturn]] void throw_too_large_for_memory(std::int64_t rows, std::size_t row_bytes);

/// `vector.reserve(rows)`, or throw_too_large_for_memory when it is refused.
template <class Vector>
void reserve_rows(Vector& vector, std::int64_t rows) {
  try {
    vector.reserve(static_cast<std::size_t>(rows));
  } catch (const std::bad_alloc&) {
    throw_too_large_for_memory(rows, sizeof(typename Vector::value_type));
  } catch (const std::length_error&) {
    throw_too_large_for_memory(rows, sizeof(typename Vector::value_type));
  }
}

}  // namespace trackline
