// The one reader of every input file, io::detail::read_text_file (scenario/yaml_reader.hpp),
// on what is not a regular file (issue 21 item 2): it opens without blocking and types the
// open descriptor, so a FIFO no one writes cannot hang it; with FileKinds::regular_only
// (trackline report's files in DIR) a FIFO, a device or a symbolic link is refused by name.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/scratch_directory.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace test_read_text_file {
using namespace trackline;
using io::detail::FileKinds;
using io::detail::read_text_file;
namespace fs = std::filesystem;

/// The message of the InputError that `read` throws ("" if it throws none or another).
template <typename Read>
std::string input_error(Read read) {
  try {
    read();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadTextFile, AFifoNoOneWritesReadsAsEmptyAndDoesNotHang) {
  const test::ScratchDirectory dir("read-fifo");
  const fs::path fifo = dir.path / "manifest.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Before, the blocking open waited for a writer forever (the test would time out).
  EXPECT_EQ(read_text_file(fifo, "manifest", 1024), "");
}

TEST(ReadTextFile, RegularOnlyRefusesAFifoADeviceAndALinkByWhatTheyAre) {
  const test::ScratchDirectory dir("read-regular-only");
  const fs::path fifo = dir.path / "summary.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(input_error([&] { (void)read_text_file(fifo, "summary", 1024, FileKinds::regular_only); }),
            "cannot read summary '" + fifo.string() + "': a FIFO, not a regular file");
  EXPECT_EQ(input_error([] { (void)read_text_file("/dev/null", "figure", 1024, FileKinds::regular_only); }),
            "cannot read figure '/dev/null': a character device, not a regular file");

  const fs::path target = dir.path / "target.svg";
  std::ofstream(target) << "<svg/>";
  const fs::path link = dir.path / "route.svg";
  fs::create_symlink(target, link);
  EXPECT_EQ(input_error([&] { (void)read_text_file(link, "figure", 1024, FileKinds::regular_only); }),
            "cannot read figure '" + link.string() + "': a symbolic link, not a regular file");
  // The same files as any reader sees them: the link is followed, the device read.
  EXPECT_EQ(read_text_file(link, "figure", 1024), "<svg/>");
  EXPECT_EQ(read_text_file("/dev/null", "figure", 1024), "");
  EXPECT_EQ(read_text_file(target, "figure", 1024, FileKinds::regular_only), "<svg/>");
}

TEST(ReadTextFile, MissingAndDirectoryKeepTheirMessages) {
  const test::ScratchDirectory dir("read-missing");
  EXPECT_EQ(input_error([&] { (void)read_text_file(dir.path / "none.yaml", "scenario", 1024); }),
            "cannot read scenario '" + (dir.path / "none.yaml").string() + "': No such file or directory");
  EXPECT_EQ(input_error([&] { (void)read_text_file(dir.path, "scenario", 1024, FileKinds::regular_only); }),
            "cannot read scenario '" + dir.path.string() + "': Is a directory");
}

}  // namespace test_read_text_file
