// libFuzzer target: what `trackline merge` reads, shard.json and rows.json
// (trackline::io::parse_shard_json, parse_rows_json, merge_sweep_parts), on arbitrary bytes.
// The input is the shard.json text, a line "----", and the rows.json text.
//
// Oracle (fuzz/README.md): every input either reads into one part whose merge succeeds or
// is refused with ScenarioError naming shard.json, rows.json or "merge", with a message.
// Anything else (another exception, a crash, a sanitizer report, a hang, or more than
// -rss_limit_mb: shard.json's counts must never size an allocation) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "merge_input fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSeparator = "\n----\n";
  const std::size_t cut = input.find(kSeparator);
  const std::string_view shard = input.substr(0, cut);
  const std::string_view rows = cut == std::string_view::npos ? std::string_view() : input.substr(cut + kSeparator.size());
  try {
    auto [info, count] = trackline::io::parse_shard_json(shard, "shard.json");
    trackline::io::SweepPart part{"dir", info, trackline::io::parse_rows_json(rows, "rows.json", info)};
    if (part.rows.size() != count) return 0;  // read_sweep_part refuses it
    for (const auto& row : part.rows)
      if (row.case_index >= info.cases || !info.shard.contains(row.case_index)) return 0;  // likewise
    if (info.shard.count != 1) return 0;  // one part is the whole only unsharded
    const trackline::io::SweepPart merged = trackline::io::merge_sweep_parts({part});
    if (merged.rows.size() != info.cases * info.controllers.size()) finding("merged row count", "");
  } catch (const trackline::io::ScenarioError& e) {
    if (std::string_view(e.what()).empty()) finding("ScenarioError without a message", "");
    const std::string& file = e.file();
    if (file != "shard.json" && file != "rows.json" && file != "merge") finding("ScenarioError names another file", e.what());
  } catch (const std::exception& e) {
    finding("unexpected exception", e.what());
  } catch (...) {
    finding("unexpected non-std exception", "");
  }
  return 0;
}
