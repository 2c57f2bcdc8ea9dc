/// @file
/// The umbrella header trackline/trackline.hpp includes every public header of the core
/// library, and the version it reports is the project's.

#include "trackline/trackline.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace test_umbrella {

namespace fs = std::filesystem;

TEST(Umbrella, IncludesEveryCoreHeader) {
  const fs::path include = fs::path(TRACKLINE_SOURCE_DIR) / "include";
  std::ifstream umbrella_file(include / "trackline" / "trackline.hpp");
  ASSERT_TRUE(umbrella_file) << "cannot read the umbrella header";
  std::stringstream umbrella;
  umbrella << umbrella_file.rdbuf();
  std::set<std::string> missing;
  std::size_t headers = 0;
  for (const char* folder : {"core", "plant", "guidance", "control", "sim", "metrics", "paper"}) {
    for (const auto& entry : fs::directory_iterator(include / "trackline" / folder)) {
      if (entry.path().extension() != ".hpp") continue;
      ++headers;
      const std::string name = "trackline/" + std::string(folder) + "/" + entry.path().filename().string();
      if (umbrella.str().find("#include \"" + name + "\"") == std::string::npos) missing.insert(name);
    }
  }
  EXPECT_GT(headers, 40u);
  EXPECT_TRUE(missing.empty()) << "trackline/trackline.hpp leaves out " << ::testing::PrintToString(missing);
}

TEST(Version, IsTheProjectsAndHasARevision) {
  EXPECT_EQ(trackline::version, std::to_string(trackline::version_major) + "." +
                                    std::to_string(trackline::version_minor) + "." +
                                    std::to_string(trackline::version_patch));
  // The CMakeLists.txt project() line is the one place the version is set.
  std::ifstream cmake(fs::path(TRACKLINE_SOURCE_DIR) / "CMakeLists.txt");
  std::stringstream text;
  text << cmake.rdbuf();
  EXPECT_NE(text.str().find("project(trackline VERSION " + std::string(trackline::version) + " "), std::string::npos);
  const std::string_view revision = trackline::build_revision();
  EXPECT_FALSE(revision.empty());
  if (revision != "unknown") {
    EXPECT_GE(revision.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(revision[i]))) << revision;
  }
}

}  // namespace test_umbrella
