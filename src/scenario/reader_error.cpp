#include "trackline/scenario/reader_error.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io {

/// "file:line:col: key.path: problem"; the position is left out when unknown (line 0) and
/// the key path when empty (a syntax error belongs to no key). Keys and values quoted from
/// the input may hold control characters or bytes that are not UTF-8 (from an escape in a
/// quoted scalar, an override or a file name): they are escaped, so the message stays one
/// readable line.
std::string detail::compose_message(const std::string& file, int line, int column, const std::string& key_path,
                                    const std::string& problem) {
  std::string message = file;
  // An override is named by its whole text; one longer than a line (a generated list, a
  // pasted mistake) is cut at a UTF-8 character boundary, with its length.
  if (constexpr std::size_t kShown = 80; file.starts_with("--set ") && file.size() > kShown + 16) {
    std::size_t cut = kShown;
    while (cut > 0 && (static_cast<unsigned char>(file[cut]) & 0xC0) == 0x80) --cut;
    message = file.substr(0, cut) + "... (" + std::to_string(file.size() - 6) + " bytes)";
  }
  if (line > 0) message += ':' + std::to_string(line) + ':' + std::to_string(column);
  message += ": ";
  if (!key_path.empty()) message += key_path + ": ";
  message += problem;
  return detail::printable_text(message);
}

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key_path, std::string problem)
    : std::runtime_error(detail::compose_message(file, line, column, key_path, problem)),
      errors_{ScenarioProblem{std::move(file), line, column, std::move(key_path), std::move(problem)}},
      found_(1) {}

ScenarioError::ScenarioError(std::vector<ScenarioProblem> errors, std::size_t found)
    : ScenarioError(errors.at(0).file, errors.at(0).line, errors.at(0).column, errors.at(0).key_path,
                    errors.at(0).problem) {
  found_ = std::max(found, errors.size());
  if (errors.size() > scenario_max_errors) errors.resize(scenario_max_errors);
  errors_ = std::move(errors);
}

std::string ScenarioError::report() const {
  if (found_ <= 1) return what();
  std::string out;
  for (const ScenarioProblem& e : errors_)
    out += detail::compose_message(e.file, e.line, e.column, e.key_path, e.problem) + '\n';
  if (found_ > errors_.size())
    out += "first " + std::to_string(errors_.size()) + " of " + std::to_string(found_) + " errors shown";
  else
    out += std::to_string(found_) + " errors";
  return out;
}

}  // namespace trackline::io
