// MAT files (issue 11, requirement 2): what --format mat writes reads back through libmatio
// with exactly the numbers of the CSV and the keys and values of the JSON summary, under
// names a MATLAB user can type, byte-identical from run to run, and through the batch
// (whole or absent).
#include <gtest/gtest.h>

#include "support/scratch_directory.hpp"
#include <matio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "trackline/output/atomic_file.hpp"
#include "trackline/output/csv.hpp"
#include "trackline/output/gnuplot.hpp"
#include "trackline/output/json.hpp"
#include "trackline/output/mat.hpp"
#include "trackline/output/plot.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/study/recorded_run.hpp"
#include "trackline/study/sweep.hpp"

namespace test_mat {
using trackline::test::read_whole;
using trackline::test::ScratchDirectory;
namespace fs = std::filesystem;
using namespace trackline;
using io::MatField;
using io::MatValue;

struct MatCloser {
  void operator()(mat_t* m) const noexcept { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const noexcept { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

MatVar read_var(const fs::path& file, const char* name) {
  MatFile mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) return nullptr;
  return MatVar(Mat_VarRead(mat.get(), name));
}

/// The field `name` of a 1-by-1 struct (owned by the struct).
matvar_t* field(matvar_t* record, const char* name) {
  if (record == nullptr || record->class_type != MAT_C_STRUCT) return nullptr;
  return Mat_VarGetStructFieldByName(record, name, 0);
}

/// A double column's values; an empty vector (and a test failure) for anything else.
std::vector<double> doubles(const matvar_t* v) {
  if (v == nullptr || v->class_type != MAT_C_DOUBLE || v->rank != 2 || v->dims[1] != 1) {
    ADD_FAILURE() << "not a double column";
    return {};
  }
  const auto* data = static_cast<const double*>(v->data);
  return {data, data + v->dims[0]};
}

/// The UTF-16 code units of a char row as written (MAT_T_UTF16, the dimensions counting
/// code units); empty (and a test failure) for anything else.
std::u16string char_units(const matvar_t* v) {
  if (v == nullptr || v->class_type != MAT_C_CHAR || v->rank != 2 || v->dims[0] != 1 || v->data_type != MAT_T_UTF16 ||
      v->nbytes != 2 * v->dims[1]) {
    ADD_FAILURE() << "not a UTF-16 char row";
    return {};
  }
  if (v->dims[1] == 0) return {};
  const auto* data = static_cast<const char16_t*>(v->data);
  return {data, data + v->dims[1]};
}

/// UTF-16 code units as UTF-8 (a lone surrogate as U+FFFD).
std::string utf8(std::u16string_view units) {
  std::string out;
  const auto put = [&](char32_t c) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  };
  for (std::size_t i = 0; i < units.size(); ++i) {
    const char32_t u = units[i];
    if (u >= 0xD800 && u < 0xDC00 && i + 1 < units.size() && units[i + 1] >= 0xDC00 && units[i + 1] < 0xE000) {
      put(0x10000 + ((u - 0xD800) << 10) + (units[i + 1] - 0xDC00));
      ++i;
    } else {
      put(u >= 0xD800 && u < 0xE000 ? 0xFFFD : u);
    }
  }
  return out;
}

/// The text of a char row, as UTF-8.
std::string text(const matvar_t* v) { return utf8(char_units(v)); }

/// Equal as doubles bit for bit, NaN equal to NaN.
bool same(double a, double b) { return std::isnan(a) ? std::isnan(b) : std::memcmp(&a, &b, sizeof a) == 0; }

/// The CSV text of one number read back as trackline writes them (csv.hpp).
double csv_number(const std::string& cell) {
  if (cell == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (cell == "inf") return std::numeric_limits<double>::infinity();
  if (cell == "-inf") return -std::numeric_limits<double>::infinity();
  double v = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  EXPECT_TRUE(error == std::errc() && end == cell.data() + cell.size()) << cell;
  return v;
}

/// The columns of a CSV of numbers: header name -> values.
std::vector<std::pair<std::string, std::vector<double>>> csv_columns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<std::string, std::vector<double>>> columns;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) columns.push_back({name, {}});
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) columns.at(c).second.push_back(csv_number(cell));
    EXPECT_EQ(c, columns.size());
  }
  return columns;
}

TEST(MatNames, BecomeMatlabIdentifiers) {
  EXPECT_EQ(io::mat_name("fdo-tlc"), "fdo_tlc");
  EXPECT_EQ(io::mat_name("vessel.T"), "vessel_T");
  EXPECT_EQ(io::mat_name("disturbance.sine[0].amplitude"), "disturbance_sine_0__amplitude");
  EXPECT_EQ(io::mat_name("t_s"), "t_s");
  EXPECT_EQ(io::mat_name("5x"), "x5x");
  EXPECT_EQ(io::mat_name("_a"), "x_a");
  EXPECT_EQ(io::mat_name(""), "x");
  EXPECT_EQ(io::mat_name(std::string(80, 'a')).size(), 63u);
  EXPECT_EQ(io::mat_name("case"), "case_") << "a keyword cannot follow a dot";
  EXPECT_EQ(io::mat_name("end"), "end_");
  EXPECT_EQ(io::mat_name("cases"), "cases");
}

TEST(MatFormats, ParseTheThreeWords) {
  EXPECT_EQ(io::parse_data_formats("csv"), (io::DataFormats{true, false}));
  EXPECT_EQ(io::parse_data_formats("mat"), (io::DataFormats{false, true}));
  EXPECT_EQ(io::parse_data_formats("both"), (io::DataFormats{true, true}));
  EXPECT_FALSE(io::parse_data_formats("MAT"));
  EXPECT_FALSE(io::parse_data_formats(""));
  EXPECT_FALSE(io::parse_data_formats("hdf5"));
}

/// A short run of the paper's case 2, its CSV text and its summary.
struct ShortRun {
  Scenario scenario;
  io::RecordedRun run;
  io::Json summary;
  std::string csv;
};

ShortRun short_run() {
  ShortRun r{paper::case_scenario(2, ControllerType::fdo_tlc), {}, {}, {}};
  r.scenario.simulation.duration = 20.0;
  r.run = io::simulate_recorded(Validated<Scenario>(r.scenario));
  r.summary = io::summary_json(r.scenario, r.run.result);
  r.csv = io::trajectory_csv(r.run.samples);
  return r;
}

TEST(MatFile, TrajectoryAndSummaryReadBackAsTheCsvAndJson) {
  const ShortRun r = short_run();
  ScratchDirectory dir("mat-trajectory");
  const fs::path file = dir.path / "trajectory.mat";
  {
    io::OutputBatch batch;
    io::add_mat_file(batch, file,
                     {{"trajectory", io::trajectory_mat(r.run.samples)}, {"summary", io::mat_from_json(r.summary)}});
    EXPECT_FALSE(fs::exists(file)) << "visible before the commit";
    batch.commit();
  }
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(io::temporary_path(file)));

  const MatVar trajectory = read_var(file, "trajectory");
  ASSERT_TRUE(trajectory);
  ASSERT_EQ(trajectory->class_type, MAT_C_STRUCT);
  // Every CSV column, in order, with the same numbers bit for bit.
  const auto columns = csv_columns(r.csv);
  ASSERT_EQ(columns.size(), io::trajectory_columns().size());
  ASSERT_EQ(Mat_VarGetNumberOfFields(trajectory.get()), columns.size());
  char* const* names = Mat_VarGetStructFieldnames(trajectory.get());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto& [name, values] = columns[c];
    EXPECT_EQ(std::string(names[c]), name);
    const std::vector<double> got = doubles(field(trajectory.get(), name.c_str()));
    ASSERT_EQ(got.size(), values.size()) << name;
    ASSERT_EQ(got.size(), r.run.samples.size());
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(same(got[i], values[i])) << name << " row " << i;
  }

  const MatVar summary = read_var(file, "summary");
  ASSERT_TRUE(summary);
  ASSERT_EQ(Mat_VarGetNumberOfFields(summary.get()), r.summary.size());
  for (const auto& [key, value] : r.summary.items()) {
    matvar_t* f = field(summary.get(), key.c_str());
    ASSERT_NE(f, nullptr) << key;
    if (value.is_string()) {
      EXPECT_EQ(text(f), value.get<std::string>()) << key;
    } else {
      const std::vector<double> got = doubles(f);
      ASSERT_EQ(got.size(), 1u) << key;
      EXPECT_TRUE(same(got[0], value.is_null() ? std::nan("") : value.get<double>())) << key;
    }
  }
  EXPECT_EQ(text(field(summary.get(), "controller")), "fdo-tlc");
  EXPECT_EQ(doubles(field(summary.get(), "steps")),
            std::vector<double>{static_cast<double>(r.scenario.simulation.steps())});
}

TEST(MatFile, SameValuesGiveTheSameBytesAndTheFixedHeader) {
  const ShortRun r = short_run();
  ScratchDirectory dir("mat-bytes");
  const std::vector<MatField> vars{{"trajectory", io::trajectory_mat(r.run.samples)},
                                   {"summary", io::mat_from_json(r.summary)}};
  io::write_mat_file(dir.path / "a.mat", "a.mat", vars);
  sleep(1);  // a date in the header would now differ
  io::write_mat_file(dir.path / "b.mat", "b.mat", vars);
  const std::string a = read_whole(dir.path / "a.mat");
  ASSERT_GT(a.size(), 128u);
  EXPECT_EQ(a, read_whole(dir.path / "b.mat"));
  ASSERT_LE(io::mat_header().size(), 116u) << "the header's text field";
  EXPECT_EQ(a.substr(0, io::mat_header().size()), io::mat_header());
  MatFile mat(Mat_Open((dir.path / "a.mat").c_str(), MAT_ACC_RDONLY));
  ASSERT_TRUE(mat);
  EXPECT_EQ(Mat_GetVersion(mat.get()), MAT_FT_MAT5);
}

TEST(MatFile, JsonKindsAndNamesMapAsDocumented) {
  ScratchDirectory dir("mat-json");
  const io::Json j = io::Json::parse(
      R"({"a-b": 1.5, "none": null, "yes": true, "list": [1, null, 3], "names": ["x", ""], "empty": [],
          "nested": {"fdo-tlc": {"q50": 2}}, "a_b": 7})");
  const fs::path file = dir.path / "j.mat";
  io::write_mat_file(file, file, {{"s", io::mat_from_json(j)}, {"9lives", MatValue::string("")}});
  const MatVar s = read_var(file, "s");
  ASSERT_TRUE(s);
  EXPECT_EQ(doubles(field(s.get(), "a_b")), std::vector<double>{1.5});
  EXPECT_EQ(doubles(field(s.get(), "a_b_2")), std::vector<double>{7.0}) << "a clash gets a suffix";
  EXPECT_TRUE(std::isnan(doubles(field(s.get(), "none")).at(0)));
  matvar_t* yes = field(s.get(), "yes");
  ASSERT_NE(yes, nullptr);
  EXPECT_TRUE(yes->isLogical);
  const std::vector<double> list = doubles(field(s.get(), "list"));
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0], 1.0);
  EXPECT_TRUE(std::isnan(list[1]));
  matvar_t* names = field(s.get(), "names");
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->class_type, MAT_C_CELL);
  ASSERT_EQ(names->dims[0], 2u);
  EXPECT_EQ(text(Mat_VarGetCell(names, 0)), "x");
  EXPECT_EQ(text(Mat_VarGetCell(names, 1)), "");
  EXPECT_TRUE(doubles(field(s.get(), "empty")).empty());
  EXPECT_EQ(doubles(field(field(field(s.get(), "nested"), "fdo_tlc"), "q50")), std::vector<double>{2.0});
  const MatVar lives = read_var(file, "x9lives");
  ASSERT_TRUE(lives) << "a variable name that starts with a digit gets an x";
  EXPECT_EQ(text(lives.get()), "");
  EXPECT_THROW((void)io::mat_from_json(io::Json::parse(R"([1, "a"])")), std::invalid_argument);
}

TEST(MatFile, SweepCasesHoldTheCsvCells) {
  std::vector<io::CaseRow> rows(3);
  rows[0].case_index = 0;
  rows[0].controller = ControllerType::tlc;
  rows[0].values = {"0.4", "a, b"};
  rows[0].status = io::CaseStatus::converged;
  for (std::size_t m = 0; m < rows[0].metrics.size(); ++m) rows[0].metrics[m] = 0.1 * static_cast<double>(m + 1);
  rows[0].steps = 100;
  rows[1] = rows[0];
  rows[1].controller = ControllerType::fdo_tlc;
  rows[1].values = {"1e-3", "c"};
  rows[1].status = io::CaseStatus::non_finite;
  rows[1].metrics[3] = std::numeric_limits<double>::quiet_NaN();
  rows[1].reason = "non-finite at step 3";
  rows[2] = rows[0];
  rows[2].case_index = 1;
  rows[2].status = io::CaseStatus::invalid;
  rows[2].steps = 0;
  rows[2].reason = "vessel.T: -1 must be > 0";
  const std::vector<std::string> parameters{"vessel.T", "name"};
  ScratchDirectory dir("mat-cases");
  const fs::path file = dir.path / "cases.mat";
  io::write_mat_file(file, file, {{"cases", io::cases_mat(parameters, rows)}});
  const MatVar cases = read_var(file, "cases");
  ASSERT_TRUE(cases);
  // The fields are the cases.csv columns, in order.
  const std::vector<std::string> columns = io::sweep_columns(parameters);
  ASSERT_EQ(Mat_VarGetNumberOfFields(cases.get()), columns.size());
  char* const* names = Mat_VarGetStructFieldnames(cases.get());
  for (std::size_t c = 0; c < columns.size(); ++c) EXPECT_EQ(std::string(names[c]), io::mat_name(columns[c]));
  EXPECT_EQ(doubles(field(cases.get(), "case_")), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(doubles(field(cases.get(), "vessel_T")), (std::vector<double>{0.4, 1e-3, 0.4}));
  matvar_t* name = field(cases.get(), "name");
  ASSERT_NE(name, nullptr);
  ASSERT_EQ(name->class_type, MAT_C_CELL) << "a column of text stays text";
  EXPECT_EQ(text(Mat_VarGetCell(name, 0)), "a, b");
  matvar_t* controller = field(cases.get(), "controller");
  EXPECT_EQ(text(Mat_VarGetCell(controller, 1)), "fdo-tlc");
  EXPECT_EQ(text(Mat_VarGetCell(field(cases.get(), "status"), 2)), "invalid");
  EXPECT_EQ(text(Mat_VarGetCell(field(cases.get(), "reason"), 2)), "vessel.T: -1 must be > 0");
  // Each metric as cases.csv writes it: empty (NaN) for the invalid row.
  const std::string csv = io::cases_csv(parameters, rows);
  for (std::size_t m = 0; m < io::sweep_metric_names.size(); ++m) {
    const std::vector<double> got = doubles(field(cases.get(), std::string(io::sweep_metric_names[m]).c_str()));
    ASSERT_EQ(got.size(), 3u);
    EXPECT_TRUE(same(got[0], rows[0].metrics[m]));
    EXPECT_TRUE(same(got[1], rows[1].metrics[m]));
    EXPECT_TRUE(std::isnan(got[2]));
  }
  const std::vector<double> steps = doubles(field(cases.get(), "steps"));
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0], 100.0);
  EXPECT_TRUE(std::isnan(steps[2]));
  EXPECT_NE(csv.find(",invalid" + std::string(io::sweep_metric_names.size() + 2, ',') + "vessel.T: -1 must be > 0"),
            std::string::npos)
      << "the CSV this mirrors has empty cells there:\n"
      << csv;
}

TEST(MatFile, AnUnwritableFileNamesTheFinalFile) {
  ScratchDirectory dir("mat-unwritable");
  try {
    io::write_mat_file(dir.path / "missing" / "x.mat", "out/x.mat", {{"a", MatValue::scalar(1.0)}});
    FAIL() << "no error";
  } catch (const io::OutputError& e) {
    EXPECT_EQ(e.kind(), io::OutputError::Kind::write);
    EXPECT_NE(std::string(e.what()).find("out/x.mat"), std::string::npos) << e.what();
  }
}

TEST(MatFile, AnAbandonedBatchLeavesNoFile) {
  ScratchDirectory dir("mat-abandoned");
  const fs::path file = dir.path / "results.mat";
  {
    io::OutputBatch batch;
    io::add_mat_file(batch, file, {{"a", MatValue::scalar(1.0)}});
    EXPECT_TRUE(fs::exists(io::temporary_path(file)));
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(io::temporary_path(file)));
}

// ---- text that is not ASCII (issue 21, item 4) ------------------------------------------
// Text was written as MAT_T_UTF8 with its byte count as the dimension, which libmatio reads
// as a count of UTF-8 sequences: Mat_VarCreate read past the string's end (valgrind: invalid
// read) and put heap bytes into the file. Now it is MATLAB's char, UTF-16 code units.

// 2-, 3- and 4-byte UTF-8; the last is a surrogate pair in UTF-16 (18 code units, 24 bytes).
const std::string non_ascii = "\u00C5lesund\u2013route \u03C8 \U0001F600";
const std::u16string non_ascii_units = u"\u00C5lesund\u2013route \u03C8 \U0001F600";
// Within the Basic Multilingual Plane: what scipy's loadmat reads (see ScipyReadsNonAsciiText).
const std::string bmp_text = "\u00C5lesund\u2013route \u03C8";

TEST(MatCharUnits, AreUtf16WithOneReplacementPerInvalidByte) {
  EXPECT_EQ(io::mat_char_units("ship"), u"ship");
  EXPECT_EQ(io::mat_char_units(""), u"");
  EXPECT_EQ(io::mat_char_units(non_ascii), non_ascii_units);
  EXPECT_EQ(io::mat_char_units(non_ascii).size(), 18u);
  EXPECT_EQ(io::mat_char_units("\U0010FFFF"), (std::u16string{char16_t(0xDBFF), char16_t(0xDFFF)}));
  EXPECT_EQ(io::mat_char_units(std::string("a\0b", 3)), (std::u16string{u'a', 0, u'b'}));
  EXPECT_EQ(io::mat_char_units("\xFF"), u"\uFFFD");
  EXPECT_EQ(io::mat_char_units("x\xE2\x80"), u"x\uFFFD\uFFFD") << "a truncated sequence, byte by byte";
  EXPECT_EQ(io::mat_char_units("\xED\xA0\x80"), u"\uFFFD\uFFFD\uFFFD") << "an encoded surrogate";
  EXPECT_EQ(io::mat_char_units("\xC0\xAF"), u"\uFFFD\uFFFD") << "an overlong form";
}

/// A file with the text as a variable, in a cell column and in a run's summary (its scenario).
void write_text_file(const fs::path& file, const std::string& value) {
  ShortRun r = short_run();
  r.scenario.name = value;
  const io::Json summary = io::summary_json(r.scenario, r.run.result);
  io::write_mat_file(file, file,
                     {{"name", MatValue::string(value)},
                      {"names", MatValue::strings({value, "\u03C8", ""})},
                      {"summary", io::mat_from_json(summary)}});
}

TEST(MatFile, NonAsciiTextReadsBackThroughMatioAsWritten) {
  ScratchDirectory dir("mat-non-ascii");
  const fs::path file = dir.path / "text.mat";
  write_text_file(file, non_ascii);
  const MatVar name = read_var(file, "name");
  ASSERT_TRUE(name);
  EXPECT_EQ(name->dims[1], 18u) << "MATLAB's length: UTF-16 code units";
  EXPECT_EQ(char_units(name.get()), non_ascii_units);
  EXPECT_EQ(text(name.get()), non_ascii);
  const MatVar names = read_var(file, "names");
  ASSERT_TRUE(names);
  ASSERT_EQ(names->class_type, MAT_C_CELL);
  EXPECT_EQ(text(Mat_VarGetCell(names.get(), 0)), non_ascii);
  EXPECT_EQ(text(Mat_VarGetCell(names.get(), 1)), "\u03C8");
  EXPECT_EQ(text(Mat_VarGetCell(names.get(), 2)), "");
  const MatVar summary = read_var(file, "summary");
  EXPECT_EQ(text(field(summary.get(), "scenario")), non_ascii);
  // Nothing but the values in the file: the same text gives the same bytes, and an invalid
  // byte is one U+FFFD, not what follows it in memory.
  write_text_file(dir.path / "again.mat", non_ascii);
  EXPECT_EQ(read_whole(file), read_whole(dir.path / "again.mat"));
  io::write_mat_file(dir.path / "bad.mat", "bad.mat", {{"bad", MatValue::string("a\xF0\x9F")}});
  EXPECT_EQ(char_units(read_var(dir.path / "bad.mat", "bad").get()), u"a\uFFFD\uFFFD");
}

/// `text` in an Octave single-quoted string.
std::string octave_string(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

TEST(MatFile, OctaveReadsNonAsciiTextBack) {
  const std::optional<fs::path> octave = io::find_program("octave-cli");
  if (!octave) GTEST_SKIP() << "octave-cli is not on PATH (apt-get install octave)";
  ScratchDirectory dir("mat-octave");
  const fs::path file = dir.path / "text.mat";
  write_text_file(file, non_ascii);
  std::ofstream(dir.path / "expected.txt", std::ios::binary) << non_ascii;
  // Octave's char holds UTF-8 bytes: it converts the UTF-16 on load.
  const std::string script = "x = load(" + octave_string(file.string()) + "); e = fileread(" +
                             octave_string((dir.path / "expected.txt").string()) +
                             "); assert(strcmp(x.name, e)); assert(strcmp(x.names{1}, e)); "
                             "assert(strcmp(x.names{2}, char([207 136]))); assert(isempty(x.names{3})); "
                             "assert(strcmp(x.summary.scenario, e));";
  const std::string command = io::shell_word(octave->string()) + " --no-gui --norc --quiet --eval " +
                              io::shell_word(script) + " > " + io::shell_word((dir.path / "octave.log").string()) +
                              " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << read_whole(dir.path / "octave.log");
}

TEST(MatFile, ScipyReadsNonAsciiTextBack) {
  const fs::path python = "/usr/bin/python3";
  if (!fs::exists(python) || std::system((python.string() + " -c 'import scipy.io' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "no scipy for /usr/bin/python3 (apt-get install python3-scipy)";
  ScratchDirectory dir("mat-scipy");
  const fs::path file = dir.path / "text.mat";
  // scipy (1.10) reads a char beyond U+FFFF as one character but keeps MATLAB's length in
  // code units, and refuses the array ("buffer is too small", scipy issue 4431): the text
  // here stays within the Basic Multilingual Plane.
  write_text_file(file, bmp_text);
  std::ofstream(dir.path / "expected.txt", std::ios::binary) << bmp_text;
  std::ofstream(dir.path / "read.py") << "import sys, scipy.io\n"
                                         "d = scipy.io.loadmat(sys.argv[1])\n"
                                         "e = open(sys.argv[2], encoding='utf-8').read()\n"
                                         "assert d['name'][0] == e, repr(d['name'])\n"
                                         "assert d['names'][0, 0][0] == e, repr(d['names'])\n"
                                         "assert d['names'][1, 0][0] == '\\u03c8', repr(d['names'])\n"
                                         "assert d['summary']['scenario'][0, 0][0] == e, repr(d['summary'])\n"
                                         "# Character by character, as MATLAB holds it: no trailing NUL\n"
                                         "# or other byte from beyond the text (strings drop those).\n"
                                         "c = scipy.io.loadmat(sys.argv[1], chars_as_strings=False)['name']\n"
                                         "assert c.shape == (1, len(e)) and ''.join(c[0]) == e, repr(c)\n";
  const std::string command = python.string() + " " + io::shell_word((dir.path / "read.py").string()) + " " +
                              io::shell_word(file.string()) + " " +
                              io::shell_word((dir.path / "expected.txt").string()) + " > " +
                              io::shell_word((dir.path / "scipy.log").string()) + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << read_whole(dir.path / "scipy.log");
}

}  // namespace test_mat
