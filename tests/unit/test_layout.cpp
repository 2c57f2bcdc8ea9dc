// The dependency rule of docs/architecture.md, checked on the source tree: core/ includes only
// core/; plant/, guidance/ and control/ include core/ and themselves, never each other; the
// core library (every folder but scenario/, output/ and study/) includes no io header.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace test_layout {

namespace fs = std::filesystem;

/// The trackline folders that the files of `folder` (a header and a source folder) include.
std::map<std::string, std::set<std::string>> included_folders(const std::string& folder) {
  const fs::path root(TRACKLINE_SOURCE_DIR);
  std::map<std::string, std::set<std::string>> by_file;
  const std::regex include(R"(^\s*#\s*include\s*"trackline/([a-z_]+)/)");
  for (const fs::path& dir : {root / "include" / "trackline" / folder, root / "src" / folder}) {
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path());
      std::set<std::string>& folders = by_file[fs::relative(entry.path(), root).string()];
      for (std::string line; std::getline(in, line);) {
        std::smatch match;
        if (std::regex_search(line, match, include)) folders.insert(match[1]);
      }
    }
  }
  return by_file;
}

void expect_only(const std::string& folder, const std::set<std::string>& allowed) {
  const auto files = included_folders(folder);
  EXPECT_FALSE(files.empty()) << folder << " has no files";
  for (const auto& [file, folders] : files)
    for (const std::string& included : folders)
      EXPECT_TRUE(allowed.contains(included)) << file << " includes trackline/" << included << "/";
}

TEST(Layout, CoreIncludesOnlyCore) { expect_only("core", {"core"}); }
TEST(Layout, PlantGuidanceAndControlDoNotIncludeEachOther) {
  expect_only("plant", {"core", "plant"});
  expect_only("guidance", {"core", "guidance"});
  expect_only("control", {"core", "control"});
  expect_only("metrics", {"core", "metrics"});
}
TEST(Layout, TheCoreLibraryIncludesNoIo) {
  for (const std::string folder : {"sim", "paper"}) {
    for (const auto& [file, folders] : included_folders(folder))
      for (const std::string io : {"scenario", "output", "study"})
        EXPECT_FALSE(folders.contains(io)) << file << " includes trackline/" << io << "/";
  }
}

}  // namespace test_layout
