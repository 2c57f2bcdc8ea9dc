#pragma once
/// @file
/// The strict-YAML helpers of the scenario parser (scenario_file.cpp) that the other readers
/// of trackline_io share, so that every file trackline reads reports its problems the same
/// way. Private to the io library: not installed, not part of the public API.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace trackline::io::detail {

/// "unknown key (did you mean 'x'?)" when a key of `valid` is at most two edits from `key`
/// (ignoring case), else "unknown key (valid keys here: a, b, c)".
[[nodiscard]] std::string unknown_key_problem(std::string_view key, std::span<const std::string_view> valid);

/// The candidate nearest to `word` if it is a plausible typo: at most two edits (ignoring
/// case) and fewer edits than the longer word has letters.
[[nodiscard]] std::optional<std::string> closest_name(std::string_view word,
                                                      std::span<const std::string_view> candidates);

/// How a node looks to a user, for "expected X, got Y": "a mapping", "a list", "'abc'",
/// "the quoted string \"0.7\"", "null (an empty value)".
[[nodiscard]] std::string describe(const YAML::Node& node);

/// Why `value` is not a YAML 1.2 number (quoted, a list, "inf", ...); nullopt, with the
/// number in `parsed`, if it is one.
[[nodiscard]] std::optional<std::string> number_problem(const YAML::Node& value, double& parsed);

/// The one YAML document of `text`, which must be a mapping. `what` names the kind of file in
/// the messages, e.g. "empty sweep spec".
/// @throws ScenarioError on a syntax error, several documents, an empty text or a top level
/// that is not a mapping.
[[nodiscard]] YAML::Node load_mapping_document(std::string_view text, const std::string& file, std::string_view what);

/// The whole content of `file`.
/// @throws InputError "cannot read <what> '<file>': <reason>" if it is missing, a directory
/// or unreadable.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& file, std::string_view what);

}  // namespace trackline::io::detail
