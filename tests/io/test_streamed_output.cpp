// Streamed output (issue 4, item 8: a long run keeps flat memory): OutputBatch::open's
// stream publishes its file whole at commit() or not at all, a failed write(2) fails the
// commit with the file's name (exit 74 in the CLI), and TrajectoryCsvWriter streams exactly
// the text trajectory_csv builds in memory.
#include <gtest/gtest.h>

#include "support/scratch_directory.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_streamed_output {
using trackline::test::read_whole;
using trackline::test::ScratchDirectory;
namespace fs = std::filesystem;
using trackline::io::OutputBatch;
using trackline::io::OutputError;

/// `bytes` characters of a pattern that shifts every line, so a lost or repeated buffer
/// shows in a comparison.
std::string pattern(std::size_t bytes) {
  std::string text;
  for (std::size_t line = 0; text.size() < bytes; ++line) text += "row " + std::to_string(line) + ",abcdefghij\n";
  text.resize(bytes);
  return text;
}

TEST(StreamedOutput, TrajectoryWriterStreamsExactlyTheInMemoryText) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, trackline::ControllerType::fdo_tlc);
  sc.simulation.duration = 60.0;
  sc.output.interval = 0.0;  // a row every step: 6001 rows of changing values
  sc.validate();
  trackline::io::TrajectoryRecorder recorder(sc.simulation.steps(), sc.record_every());
  const trackline::RunResult in_memory = trackline::simulate(sc, recorder, sc.record_every());

  std::ostringstream streamed;
  trackline::io::TrajectoryCsvWriter writer(streamed);
  const trackline::RunResult streaming = trackline::simulate(sc, writer, sc.record_every());

  EXPECT_EQ(streaming.steps, in_memory.steps);
  EXPECT_EQ(streaming.metrics.itae_we, in_memory.metrics.itae_we);
  ASSERT_EQ(recorder.samples().size(), 6001U);
  EXPECT_EQ(writer.rows(), 6001);
  const std::string whole = trackline::io::trajectory_csv(recorder.samples());
  EXPECT_EQ(streamed.str().size(), whole.size());
  EXPECT_TRUE(streamed.str() == whole);  // (not EXPECT_EQ: a diff of 1 MB would bury the log)
}

TEST(StreamedOutput, RowFormatIsFixed) {
  // The header and the number forms the CLI tests and docs/cli.md rely on, including the
  // longest number and the non-finite ones.
  EXPECT_EQ(trackline::io::trajectory_header(),
            "t_s,x_m,y_m,psi_rad,r_rad_s,cross_track_m,rudder_rad,rudder_command_rad,we_rad,we_nominal_rad,"
            "eta_rad_s2,eta_hat_rad_s2,along_track_m,path_tangent_rad,curvature_1_m,segment,course_rad,speed_m_s,"
            "rudder_angle_rad\n");
  trackline::Sample s{};
  s.step = 7;
  s.time = 0.7000000000000001;
  s.vessel.x = -2.2250738585072014e-308;
  s.vessel.y = std::numeric_limits<double>::quiet_NaN();
  s.vessel.psi = std::numeric_limits<double>::infinity();
  s.vessel.r = -std::numeric_limits<double>::infinity();
  s.measurement.cross_track = -0.0;
  s.rudder = 1e300;
  s.control.rudder = 0.1;
  s.control.output_we = -1.5;
  s.control.nominal_we = 4.9406564584124654e-324;
  s.eta = 1234567.0;
  s.control.disturbance_estimate = 0.0;
  s.frame.along_track = 12.5;
  s.frame.tangent = -0.5;
  s.frame.curvature = 0.0025;
  s.segment = 3;
  s.course = -7.25;
  s.speed = 1e-3;
  s.rudder_angle = 0.125;
  trackline::io::TrajectoryRowBuffer buffer;
  EXPECT_EQ(trackline::io::format_trajectory_row(s, buffer),
            "0.7000000000000001,-2.2250738585072014e-308,nan,inf,-inf,-0,1e+300,0.1,-1.5,5e-324,1234567,0,12.5,-0.5,"
            "0.0025,3,-7.25,0.001,0.125\n");
  // The longest row: eighteen 24-character numbers and the segment still fit the buffer.
  s = trackline::Sample{};
  s.time = s.vessel.x = s.vessel.y = s.vessel.psi = s.vessel.r = s.measurement.cross_track = s.rudder =
      s.control.rudder = s.control.output_we = s.control.nominal_we = s.eta = s.control.disturbance_estimate =
          s.frame.along_track = s.frame.tangent = s.frame.curvature = s.course = s.speed = s.rudder_angle =
              -2.2250738585072014e-308;
  s.segment = 123456789012345678;  // 18 digits as a double: far more than any route has
  EXPECT_EQ(trackline::io::format_trajectory_row(s, buffer).size(), 18U * 24U + 18U + 19U);
  // trajectory_csv is the header and the same rows.
  EXPECT_EQ(trackline::io::trajectory_csv({s, s}),
            trackline::io::trajectory_header() + std::string(trackline::io::format_trajectory_row(s, buffer)) +
                std::string(trackline::io::format_trajectory_row(s, buffer)));
}

TEST(StreamedOutput, WriterRefusesAStreamThatThrows) {
  std::ostringstream throwing;
  throwing.exceptions(std::ios::badbit);
  EXPECT_THROW(trackline::io::TrajectoryCsvWriter{throwing}, std::invalid_argument);
}

TEST(StreamedOutput, OpenedFileAppearsWholeOnlyAtCommit) {
  const ScratchDirectory dir("stream-commit");
  const fs::path file = dir.path / "big.csv";
  // 1 MiB + 3 bytes in pieces of varying size: many 64 KiB buffers and a partial last one.
  const std::string content = pattern((std::size_t{1} << 20) + 3);
  {
    OutputBatch batch;
    std::ostream& out = batch.open(file);
    EXPECT_TRUE(fs::exists(trackline::io::temporary_path(file)));  // created at open()
    std::size_t offset = 0;
    for (std::size_t piece = 1; offset < content.size(); piece = piece * 3 % 70001 + 1) {
      const std::size_t n = std::min(piece, content.size() - offset);
      out.write(content.data() + offset, static_cast<std::streamsize>(n));
      offset += n;
    }
    out << "tail";
    EXPECT_TRUE(out.good());
    batch.write(dir.path / "summary.json", "{}\n");
    EXPECT_FALSE(fs::exists(file));
    EXPECT_FALSE(fs::exists(dir.path / "summary.json"));
    const std::vector<fs::path> committed = batch.commit();
    ASSERT_EQ(committed.size(), 2U);
    EXPECT_EQ(committed[0], file);
  }
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(file)));
  const std::string written = read_whole(file);
  EXPECT_EQ(written.size(), content.size() + 4);
  EXPECT_TRUE(written == content + "tail");
  EXPECT_EQ(read_whole(dir.path / "summary.json"), "{}\n");
}

TEST(StreamedOutput, AbandonedStreamLeavesTheOldFileAndNoTemporary) {
  const ScratchDirectory dir("stream-abandon");
  const fs::path file = dir.path / "trajectory.csv";
  std::ofstream(file) << "old\n";
  {
    OutputBatch batch;
    std::ostream& out = batch.open(file);
    out << pattern(200000);  // beyond one buffer: some of it is already in the temporary
    EXPECT_GT(fs::file_size(trackline::io::temporary_path(file)), 0U);
  }  // destroyed without commit, as when an exception unwinds through `trackline run`
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(file)));
  EXPECT_EQ(read_whole(file), "old\n");

  OutputBatch batch;
  batch.open(dir.path / "a.csv") << "a";
  batch.discard();
  EXPECT_FALSE(fs::exists(dir.path / "a.csv"));
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(dir.path / "a.csv")));
  EXPECT_TRUE(batch.commit().empty());  // nothing left to publish
}

TEST(StreamedOutput, OpenInAMissingDirectoryIsAWriteError) {
  const ScratchDirectory dir("stream-missing");
  OutputBatch batch;
  try {
    (void)batch.open(dir.path / "no-such-dir" / "trajectory.csv");
    FAIL() << "open() in a missing directory succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.kind(), OutputError::Kind::write);
    EXPECT_NE(std::string(e.what()).find("trajectory.csv"), std::string::npos) << e.what();
  }
}

/// Lowers the file size limit (RLIMIT_FSIZE) for the scope, with SIGXFSZ ignored so that a
/// write past it fails with EFBIG instead of killing the process: a disk that fills up.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previous_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit lowered = previous_;
    lowered.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &lowered) == 0;
  }
  ~FileSizeLimit() { restore(); }
  void restore() {
    if (restored_) return;
    restored_ = true;
    ::setrlimit(RLIMIT_FSIZE, &previous_);
    ::signal(SIGXFSZ, previous_handler_);
  }
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  rlimit previous_{};
  sighandler_t previous_handler_{};
  bool ok_ = false;
  bool restored_ = false;
};

TEST(StreamedOutput, FailedWriteFailsTheCommitAndPublishesNothing) {
  const ScratchDirectory dir("stream-full");
  const fs::path file = dir.path / "trajectory.csv";
  const fs::path summary = dir.path / "summary.json";
  std::ofstream(file) << "old\n";
  OutputBatch batch;
  std::ostream& out = batch.open(file);
  {
    FileSizeLimit limit(100000);
    ASSERT_TRUE(limit.ok());
    out << pattern(1000000);  // the 2nd 64 KiB buffer crosses the limit
    EXPECT_TRUE(out.bad()) << "the stream did not see the failed write";
    out << "more";  // dropped, and harmless
  }
  batch.write(summary, "{}\n");
  try {
    batch.commit();
    FAIL() << "commit() published a file whose writes failed";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.kind(), OutputError::Kind::write);  // exit 74 in the CLI
    const std::string message = e.what();
    EXPECT_NE(message.find("cannot write " + file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  }
  batch.discard();
  EXPECT_EQ(read_whole(file), "old\n");
  EXPECT_FALSE(fs::exists(summary));
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(file)));
  EXPECT_FALSE(fs::exists(trackline::io::temporary_path(summary)));
}

}  // namespace test_streamed_output
