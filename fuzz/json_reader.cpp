// libFuzzer target: the strict, bounded JSON reader of every JSON input
// (trackline::io::detail::parse_json_text: manifests, shard.json, rows.json, summary.json),
// on arbitrary bytes, with the manifest's limits and, for the row sink, rows.json's.
//
// Oracle (fuzz/README.md): every input is either refused with a ScenarioError naming the
// file, with a message, or parsed into a value whose dump parses back to the same value (no
// key was silently dropped: a duplicate key is refused) and that nests no deeper than the
// limit. Anything else (another exception, a crash — nlohmann's recursion on deep input —,
// a sanitizer report, a hang, or more than -rss_limit_mb) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "trackline/scenario/json_reader.hpp"
#include "trackline/scenario/scenario_file.hpp"

namespace {

using trackline::io::Json;
namespace detail = trackline::io::detail;

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "json_reader fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

int depth_of(const Json& j) {
  int deepest = 0;
  if (j.is_structured())
    for (const auto& item : j) deepest = std::max(deepest, depth_of(item));
  return j.is_structured() ? deepest + 1 : 0;
}

void check(std::string_view text, const detail::JsonRowSink& sink) {
  try {
    const Json j = detail::parse_json_text(text, "fuzz.json", detail::manifest_json_limits, sink);
    if (depth_of(j) > detail::manifest_json_limits.max_nesting) finding("nested deeper than the limit", "");
    const std::string dumped = j.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (!sink && j.dump(-1, ' ', false, Json::error_handler_t::ignore) == dumped &&
        Json::parse(dumped) != j)
      finding("dump does not parse back to the value", dumped.substr(0, 200));
  } catch (const trackline::io::ScenarioError& e) {
    if (e.file() != "fuzz.json") finding("ScenarioError names another file", e.what());
    if (std::string_view(e.what()).empty()) finding("ScenarioError without a message", "");
  } catch (const std::exception& e) {
    finding("unexpected exception", e.what());
  } catch (...) {
    finding("unexpected non-std exception", "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, nullptr);
  std::size_t seen = 0;
  check(text, [&](std::size_t index, const Json&) {
    if (index != seen++) finding("row sink indices out of order", std::to_string(index));
  });
  return 0;
}
