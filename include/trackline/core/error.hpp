#pragma once
/// @file
/// The one exception type for bad caller input, and the cold helpers that throw it.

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

}  // namespace trackline
