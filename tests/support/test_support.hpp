#pragma once
// Shared helpers of the core test suite: the seed and size of the randomised families, and
// small numerical tools (central differences) used by several files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

#include "trackline/core/error.hpp"

namespace trackline::test {

namespace detail {
inline std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  // A malformed value must not silently fall back: the user asked for a specific run.
  if (end == nullptr || *end != '\0') {
    ADD_FAILURE() << name << "='" << text << "' is not an unsigned integer";
    return fallback;
  }
  return value;
}
}  // namespace detail

/// Seed of the randomised families: $TRACKLINE_TEST_SEED, else the CMake default. Every
/// randomised test prints it on failure (SCOPED_TRACE) so the failing run can be repeated.
inline std::uint64_t seed() { return detail::env_or("TRACKLINE_TEST_SEED", TRACKLINE_TEST_SEED_DEFAULT); }

/// Cases per randomised family: $TRACKLINE_TEST_CASES, else the CMake default (at least 1).
inline int cases() {
  const std::uint64_t n = detail::env_or("TRACKLINE_TEST_CASES", TRACKLINE_TEST_CASES_DEFAULT);
  return n < 1 ? 1 : static_cast<int>(n);
}

/// One engine per test, derived from the global seed and a per-test salt so that families do
/// not share their random streams (adding a test does not change another test's cases).
inline std::mt19937_64 engine(std::uint64_t salt) { return std::mt19937_64(seed() ^ (salt * 0x9E3779B97F4A7C15ull)); }

inline std::string seed_note() { return "TRACKLINE_TEST_SEED=" + std::to_string(seed()); }

/// Central difference (f(x + h) - f(x - h)) / (2h), O(h^2) accurate.
template <class F>
double central_difference(F&& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

/// |a - b| <= rel * max(|a|, |b|, floor): relative comparison that does not explode at 0.
inline ::testing::AssertionResult near_relative(double a, double b, double rel, double floor = 1e-300) {
  const double scale = std::max({std::abs(a), std::abs(b), floor});
  if (std::abs(a - b) <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative difference " << std::abs(a - b) / scale
                                       << " > " << rel;
}

/// The validation-table check: `validate()` must throw trackline::ParameterError whose where()
/// is `key` (and, with `message_names_key`, whose message names it too).
template <class Validate>
void expect_rejected(Validate&& validate, const std::string& key, bool message_names_key) {
  try {
    validate();
    ADD_FAILURE() << "accepted";
  } catch (const trackline::ParameterError& e) {
    EXPECT_EQ(e.where(), key) << e.what();
    if (message_names_key) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

/// The full validation-table check: `validate()` must throw trackline::ParameterError whose
/// where() is `key` and whose message is "`key` = `value` `rule...`" (the value as
/// format_number prints it) and contains `rule`.
template <class Validate>
void expect_rejected_with(Validate&& validate, const std::string& key, double value, const std::string& rule) {
  try {
    validate();
    ADD_FAILURE() << key << " = " << trackline::format_number(value) << " accepted";
  } catch (const trackline::ParameterError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.where(), key) << message;
    const std::string head = key + " = " + trackline::format_number(value) + ' ';
    EXPECT_EQ(message.rfind(head, 0), 0u) << "expected to start with '" << head << "': " << message;
    EXPECT_NE(message.find(rule), std::string::npos) << "expected the rule '" << rule << "': " << message;
  }
}

/// Uniform on [low, high].
inline double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

/// Log-uniform on [low, high], 0 < low < high: for positive scale parameters.
inline double log_uniform(std::mt19937_64& rng, double low, double high) {
  return std::exp(uniform(rng, std::log(low), std::log(high)));
}

}  // namespace trackline::test
