// Provenance (issue 11, item 4): SHA-256 against the FIPS 180-2 examples, the UTC time stamp,
// and io::add_manifest: the manifest lists every file of its batch (streamed ones too) with
// the size and hash of what the commit publishes, and appears with them or not at all.
#include <gtest/gtest.h>

#include "support/scratch_directory.hpp"


#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "trackline/output/manifest.hpp"

namespace test_manifest {
using trackline::test::read_whole;
using trackline::test::ScratchDirectory;
namespace fs = std::filesystem;
using trackline::io::Json;
using trackline::io::OutputBatch;

TEST(Sha256, MatchesTheStandardsExamples) {
  // FIPS 180-2, appendix B.1 and B.2, and the empty message.
  EXPECT_EQ(trackline::io::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(trackline::io::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(trackline::io::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, OfAFileEqualsThatOfItsBytesAcrossReadBuffers) {
  const ScratchDirectory dir("manifest-file");
  // A million 'a' (FIPS 180-2 B.3), more than one 64 KiB read.
  const std::string million(1'000'000, 'a');
  std::ofstream(dir.path / "a.txt", std::ios::binary) << million;
  EXPECT_EQ(trackline::io::sha256_file(dir.path / "a.txt"),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_THROW((void)trackline::io::sha256_file(dir.path / "missing"), trackline::io::OutputError);
}

TEST(UtcTimestamp, IsIso8601WithMilliseconds) {
  using namespace std::chrono;
  // 2026-12-17T08:35:39.123Z
  const sys_days day = year{2026} / December / 17;
  const auto time = system_clock::time_point(day) + hours{8} + minutes{35} + seconds{39} + milliseconds{123};
  EXPECT_EQ(trackline::io::utc_timestamp(time), "2026-12-17T08:35:39.123Z");
  EXPECT_EQ(trackline::io::utc_timestamp(system_clock::time_point(sys_days(year{1970} / January / 1))),
            "1970-01-01T00:00:00.000Z");
}

TEST(AddManifest, ListsEveryFileOfTheBatchWithWhatTheCommitPublishes) {
  const ScratchDirectory dir("manifest-batch");
  OutputBatch batch;
  batch.write(dir.path / "summary.json", "{\"itae\": 1}\n");
  std::ostream& streamed = batch.open(dir.path / "trajectory.csv");
  std::string rows;
  for (int i = 0; i < 20000; ++i) rows += std::to_string(i) + ",0.5\n";
  streamed << rows;  // still partly in the stream's buffer: add_manifest must flush it first
  fs::create_directories(dir.path / "printed");
  batch.write(dir.path / "printed" / "case1.csv", "t\n0\n");
  trackline::io::add_manifest(batch, dir.path, Json{{"command", "test"}});

  // Nothing is visible before the commit, the manifest included.
  EXPECT_FALSE(fs::exists(dir.path / "manifest.json"));
  EXPECT_FALSE(fs::exists(dir.path / "trajectory.csv"));
  batch.commit();

  const Json manifest = Json::parse(read_whole(dir.path / "manifest.json"));
  EXPECT_EQ(manifest.at("command"), "test");
  EXPECT_TRUE(manifest.contains("finished"));
  const Json& files = manifest.at("files");
  ASSERT_EQ(files.size(), 3u);
  const char* names[] = {"summary.json", "trajectory.csv", "printed/case1.csv"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(files[i].at("path"), names[i]);
    const std::string content = read_whole(dir.path / names[i]);
    EXPECT_EQ(files[i].at("bytes").get<std::uintmax_t>(), content.size()) << names[i];
    EXPECT_EQ(files[i].at("sha256"), trackline::io::sha256_hex(content)) << names[i];
  }
  EXPECT_EQ(read_whole(dir.path / "trajectory.csv"), rows);
}

TEST(AddManifest, AnAbandonedBatchLeavesNoManifest) {
  const ScratchDirectory dir("manifest-abandoned");
  {
    OutputBatch batch;
    batch.write(dir.path / "summary.json", "{}\n");
    trackline::io::add_manifest(batch, dir.path, Json::object());
  }  // destroyed without a commit
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(AddManifest, AReservedFileThatWasNeverWrittenFailsNamingIt) {
  const ScratchDirectory dir("manifest-reserved");
  OutputBatch batch;
  (void)batch.reserve(dir.path / "figure.svg");  // gnuplot would write it
  try {
    trackline::io::add_manifest(batch, dir.path, Json::object());
    FAIL() << "no OutputError";
  } catch (const trackline::io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("figure.svg"), std::string::npos) << e.what();
  }
}

}  // namespace test_manifest
