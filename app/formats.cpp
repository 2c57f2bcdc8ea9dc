/// @file
/// `--format csv|mat|both` of run, compare, sweep and merge: which files hold the tables
/// (the CSV files, a MAT file for MATLAB/Octave, or both); the JSON files are always written.

#include "commands.hpp"
#include "trackline/output/mat.hpp"

namespace trackline::cli {

void add_format_option(CLI::App& command, std::string& format) {
  std::vector<std::string> words;
  for (std::string_view w : io::data_format_words) words.emplace_back(w);
  command
      .add_option("--format", format,
                  "Tables as CSV files (csv), as one MAT file for MATLAB/Octave (mat: no CSV and so no figures, "
                  "whose gnuplot scripts read the CSV), or both; the JSON files are always written")
      ->check(CLI::IsMember(words))
      ->capture_default_str();
}

io::DataFormats chosen_formats(const std::string& format) {
  // The option's check admitted only the words parse_data_formats knows.
  return io::parse_data_formats(format).value();
}

void add_run_mat(io::OutputBatch& batch, const std::filesystem::path& file, const io::Json& summary,
                 const std::vector<Sample>& samples, const YawInput& input) {
  io::add_mat_file(batch, file,
                   {{"trajectory", io::trajectory_mat(samples, input)}, {"summary", io::mat_from_json(summary)}});
}

}  // namespace trackline::cli
