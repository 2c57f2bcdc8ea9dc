// Output directories (issue 12, items 2 and 3; docs/reliability.md section 12): one process
// per directory (claim_output_directory), a figure dropped from its batch without the rest
// (OutputBatch::forget), and the files of an earlier run that a rerun does not write removed
// at its commit (add_manifest, OutputBatch::remove_at_commit), never the user's own.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/scratch_directory.hpp"
#include "trackline/output/manifest.hpp"

namespace test_output_directory {
using trackline::test::ScratchDirectory;
namespace fs = std::filesystem;
using trackline::io::Json;
using trackline::io::OutputBatch;
using trackline::io::OutputError;

TEST(ClaimOutputDirectory, RefusesADirectoryAnotherProcessHoldsNamingItsPid) {
  const ScratchDirectory dir("claim-busy");
  const fs::path out = dir.path / "out";
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The holder: claims, says so, and keeps the claim until the parent closes `done` (its
    // own copy of the write end closed first, or the read would never see the end).
    ::close(done[1]);
    ::close(ready[0]);
    try {
      trackline::io::claim_output_directory(out);
    } catch (...) {
      ::_exit(2);  // the parent's read of `ready` then fails the test
    }
    char c = 'x';
    (void)!::write(ready[1], &c, 1);
    (void)!::read(done[0], &c, 1);
    ::_exit(0);
  }
  ::close(ready[1]);
  ::close(done[0]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    trackline::io::claim_output_directory(out);
    ADD_FAILURE() << "a directory held by another process was claimed";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.kind(), OutputError::Kind::in_use);
    EXPECT_NE(std::string(e.what()).find("in use by another trackline (pid " + std::to_string(child) + ")"),
              std::string::npos)
        << e.what();
  }
  ::close(done[1]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  // The holder has exited: its lock went with it.
  EXPECT_NO_THROW(trackline::io::claim_output_directory(out));
  // Claiming again in the same process is a no-op, and leaves no file in the directory.
  EXPECT_NO_THROW(trackline::io::claim_output_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(ClaimOutputDirectory, RefusesARegularFileAsCreate) {
  const ScratchDirectory dir("claim-file");
  std::ofstream(dir.path / "file") << "x";
  try {
    trackline::io::claim_output_directory(dir.path / "file");
    ADD_FAILURE() << "a regular file was claimed";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.kind(), OutputError::Kind::create);
  }
}

TEST(OutputBatch, ForgetDropsOneFileAndCommitsTheRest) {
  const ScratchDirectory dir("batch-forget");
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "1,2\n");
  const fs::path png = batch.reserve(dir.path / "figure.png");
  std::ofstream(png) << "half a figure";
  batch.forget(dir.path / "figure.png");
  EXPECT_FALSE(fs::exists(png));
  const auto committed = batch.commit();
  ASSERT_EQ(committed.size(), 1u);
  EXPECT_TRUE(fs::exists(dir.path / "data.csv"));
  EXPECT_FALSE(fs::exists(dir.path / "figure.png"));
}

/// The fields that make a manifest trackline's (app/provenance.cpp).
Json trackline_manifest() {
  return Json{{"format", "trackline-manifest/1"}, {"trackline", {{"version", "0.1.0"}, {"revision", "test"}}}};
}

/// Writes `files` (name, content) and a manifest listing them into `dir`, as a run would.
void previous_run(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  OutputBatch batch;
  for (const auto& [name, content] : files) {
    fs::create_directories((dir / name).parent_path());
    batch.write(dir / name, content);
  }
  // As app/provenance.cpp writes it: only a manifest with trackline's format and version is
  // trusted to name files for removal.
  trackline::io::add_manifest(batch, dir, trackline_manifest());
  batch.commit();
}

TEST(AddManifest, RemovesTheFilesOfThePreviousRunThatTheNewOneDoesNotWrite) {
  const ScratchDirectory dir("manifest-stale");
  previous_run(dir.path, {{"data.csv", "old data\n"}, {"figure.png", "PNG"}, {"sub/part.csv", "part\n"}});
  std::ofstream(dir.path / "notes.txt") << "the user's own";
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "new data\n");
  trackline::io::add_manifest(batch, dir.path, Json{{"format", "trackline-manifest/1"}});
  // Nothing is removed before the commit: an abandoned rerun leaves the old run whole.
  EXPECT_TRUE(fs::exists(dir.path / "figure.png"));
  batch.commit();
  EXPECT_FALSE(fs::exists(dir.path / "figure.png"));
  EXPECT_FALSE(fs::exists(dir.path / "sub/part.csv"));
  EXPECT_TRUE(fs::exists(dir.path / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir.path / "data.csv"));
}

TEST(AddManifest, KeepsWhatTheOldManifestListsButTracklineDidNotLeaveThere) {
  const ScratchDirectory dir("manifest-stale-keep");
  const fs::path out = dir.path / "out";
  fs::create_directories(out);
  std::ofstream(dir.path / "outside.txt") << "x";
  std::ofstream(out / "edited.csv") << "edited by hand, longer than listed";
  fs::create_symlink(dir.path / "outside.txt", out / "link.txt");
  // A manifest whose entries point outside DIR, through a symlink, or at a file whose size
  // differs from what trackline wrote.
  const Json old{{"format", "trackline-manifest/1"},
                 {"files",
                  {{{"path", "../outside.txt"}, {"bytes", 1}, {"sha256", ""}},
                   {{"path", (dir.path / "outside.txt").string()}, {"bytes", 1}, {"sha256", ""}},
                   {{"path", "link.txt"}, {"bytes", 1}, {"sha256", ""}},
                   {{"path", "edited.csv"}, {"bytes", 3}, {"sha256", ""}}}}};
  std::ofstream(out / "manifest.json") << old.dump();
  OutputBatch batch;
  batch.write(out / "data.csv", "new\n");
  trackline::io::add_manifest(batch, out, Json{{"format", "trackline-manifest/1"}});
  batch.commit();
  EXPECT_TRUE(fs::exists(dir.path / "outside.txt"));
  EXPECT_TRUE(fs::is_symlink(out / "link.txt"));
  EXPECT_TRUE(fs::exists(out / "edited.csv"));
}

TEST(AddManifest, AnUnreadableOldManifestRemovesNothing) {
  const ScratchDirectory dir("manifest-stale-garbage");
  std::ofstream(dir.path / "manifest.json") << "{ not json";
  std::ofstream(dir.path / "keep.csv") << "x";
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "new\n");
  trackline::io::add_manifest(batch, dir.path, Json{{"format", "trackline-manifest/1"}});
  batch.commit();
  EXPECT_TRUE(fs::exists(dir.path / "keep.csv"));
}

// ---- issue 21 item 2: nothing removed or overwritten that trackline did not write -----------

/// Whether an output note names `file` and contains `why`.
bool noted(const fs::path& file, const std::string& why) {
  for (const std::string& note : trackline::io::output_notes())
    if (note.find(file.string()) != std::string::npos && note.find(why) != std::string::npos) return true;
  return false;
}

TEST(AddManifest, AManifestThatIsNotTracklinesRemovesNothingAndSaysSo) {
  const ScratchDirectory dir("manifest-foreign");
  std::ofstream(dir.path / "thesis.txt") << "four years";
  // Right size and even the right hash: still another tool's (or a hand-made) manifest.
  const Json foreign{
      {"format", "other-tool/1"},
      {"files", {{{"path", "thesis.txt"}, {"bytes", 10}, {"sha256", trackline::io::sha256_hex("four years")}}}}};
  std::ofstream(dir.path / "manifest.json") << foreign.dump();
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "new\n");
  trackline::io::add_manifest(batch, dir.path, trackline_manifest());
  batch.commit();
  EXPECT_TRUE(fs::exists(dir.path / "thesis.txt"));
  EXPECT_TRUE(noted(dir.path / "thesis.txt", "not trackline's"));
}

TEST(AddManifest, KeepsAnOutputReplacedByOtherContentOfTheSameSize) {
  const ScratchDirectory dir("manifest-same-size");
  previous_run(dir.path, {{"data.csv", "old\n"}, {"figure.svg", "<svg/>"}, {"table.md", "| a |"}});
  std::ofstream(dir.path / "figure.svg", std::ios::trunc) << "MINE!!";  // 6 bytes, as written
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "new\n");
  trackline::io::add_manifest(batch, dir.path, trackline_manifest());
  batch.commit();
  std::ifstream in(dir.path / "figure.svg");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "MINE!!");
  EXPECT_TRUE(noted(dir.path / "figure.svg", "SHA-256 differs"));
  EXPECT_FALSE(fs::exists(dir.path / "table.md"));  // unchanged since trackline wrote it: removed
}

TEST(AddManifest, NeverFollowsASymlinkNorLeavesTheDirectory) {
  const ScratchDirectory dir("manifest-links");
  const fs::path out = dir.path / "out";
  fs::create_directories(dir.path / "elsewhere");
  std::ofstream(dir.path / "elsewhere" / "victim.csv") << "v\n";
  previous_run(out, {{"data.csv", "old\n"}, {"sub/victim.csv", "v\n"}});
  // The directory on the way replaced by a link to another with a file of the same content.
  fs::remove_all(out / "sub");
  fs::create_directory_symlink(dir.path / "elsewhere", out / "sub");
  OutputBatch batch;
  batch.write(out / "data.csv", "new\n");
  trackline::io::add_manifest(batch, out, trackline_manifest());
  batch.commit();
  EXPECT_TRUE(fs::exists(dir.path / "elsewhere" / "victim.csv"));
}

TEST(AddManifest, KeepsAStaleFileThatIsAnInputOfTheCommand) {
  const ScratchDirectory dir("manifest-stale-input");
  previous_run(dir.path, {{"data.csv", "old\n"}, {"scenario.yaml", "name: x\n"}});
  trackline::io::register_input(dir.path / "scenario.yaml");
  OutputBatch batch;
  batch.write(dir.path / "data.csv", "new\n");
  trackline::io::add_manifest(batch, dir.path, trackline_manifest());
  batch.commit();
  EXPECT_TRUE(fs::exists(dir.path / "scenario.yaml"));
}

TEST(OutputBatch, RefusesToWriteOverAnInputThroughAnyName) {
  const ScratchDirectory dir("batch-input");
  std::ofstream(dir.path / "model.yaml") << "the user's scenario\n";
  fs::create_symlink("model.yaml", dir.path / "link.yaml");
  fs::create_hard_link(dir.path / "model.yaml", dir.path / "hard.yaml");
  trackline::io::register_input(dir.path / "link.yaml");  // read through a symlink
  for (const char* name : {"model.yaml", "link.yaml", "hard.yaml"}) {
    OutputBatch batch;
    try {
      batch.write(dir.path / name, "fitted\n");
      FAIL() << name << ": no OutputError";
    } catch (const OutputError& e) {
      EXPECT_EQ(e.kind(), OutputError::Kind::input) << name;
      EXPECT_NE(std::string(e.what()).find("input"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)batch.open(dir.path / name), OutputError) << name;
    EXPECT_THROW((void)batch.reserve(dir.path / name), OutputError) << name;
  }
  std::ifstream in(dir.path / "model.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "the user's scenario\n");
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(dir.path / "model.yaml")));
}

TEST(OutputBatch, NeverFollowsASymlinkPlantedAtATemporaryName) {
  const ScratchDirectory dir("batch-planted");
  const fs::path victim = dir.path / "victim.txt";
  std::ofstream(victim) << "precious\n";
  const auto planted = [&](const std::string& name) {
    const fs::path file = dir.path / name;
    fs::create_symlink(victim, trackline::io::temporary_path(file));
    return file;
  };
  {
    OutputBatch batch;
    EXPECT_THROW(batch.write(planted("a.json"), "overwritten\n"), OutputError);
  }
  {
    OutputBatch batch;
    EXPECT_THROW((void)batch.open(planted("b.csv")), OutputError);
  }
  {
    OutputBatch batch;
    EXPECT_THROW((void)batch.reserve(planted("c.svg")), OutputError);
  }
  std::ifstream in(victim);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious\n");
  // The planted links are reported, not removed (they are not trackline's).
  EXPECT_TRUE(fs::is_symlink(trackline::io::temporary_path(dir.path / "a.json")));
}

TEST(OutputBatch, ReplacesItsOwnLeftoverTemporary) {
  const ScratchDirectory dir("batch-leftover");
  // A temporary of a trackline killed by SIGKILL with this pid: a plain file of this user.
  std::ofstream(trackline::io::temporary_path(dir.path / "a.json")) << "half";
  OutputBatch batch;
  batch.write(dir.path / "a.json", "whole\n");
  batch.commit();
  std::ifstream in(dir.path / "a.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "whole\n");
}

TEST(OutputBatch, RefusesATemporaryReplacedBeforeTheCommit) {
  const ScratchDirectory dir("batch-replaced");
  const fs::path victim = dir.path / "victim.txt";
  std::ofstream(victim) << "precious\n";
  OutputBatch batch;
  const fs::path svg = batch.reserve(dir.path / "figure.svg");
  fs::remove(svg);
  fs::create_symlink(victim, svg);
  EXPECT_THROW(batch.commit(), OutputError);
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir.path / "figure.svg")));
}

}  // namespace test_output_directory
