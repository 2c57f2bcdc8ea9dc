#pragma once
/// @file
/// Running gnuplot on the figure scripts (output/plot.hpp writes their text): finding a
/// program on PATH, spawning one gnuplot per script in its own process group, the time they
/// may take together and killing the rest, and why a figure failed. The CLI drops a failed
/// figure's files and exits 69 after writing the data (app/figures.cpp); an interrupt kills
/// the running gnuplots with the temporaries' cleanup (atomic_file.hpp, register_child_group).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trackline::io {

/// The first executable `name` on PATH, or nullopt.
[[nodiscard]] std::optional<std::filesystem::path> find_program(std::string_view name);

/// One gnuplot invocation: variables set before the script runs (name, string value).
struct GnuplotJob {
  std::filesystem::path script;
  std::string label;  ///< how messages name the script (it may run from a temporary name)
  std::vector<std::pair<std::string, std::string>> variables;
};

/// How long [s] the gnuplots of one run_gnuplot may take together before they are killed,
/// unless the caller says otherwise (the CLI's --figure-timeout).
inline constexpr double default_figure_timeout_s = 60.0;

/// Runs `gnuplot` on every job concurrently, each in its own process group, and waits for
/// all of them, at most `timeout_s` seconds (finite and > 0): then the rest are killed
/// (SIGKILL to the group). gnuplot's own messages go to this process's stderr. A figure that
/// fails costs only itself: nothing throws, the caller drops that figure's files and keeps
/// the rest, and reports the reasons as it sees fit (the CLI exits 69 after writing the data).
/// @return one entry per job: empty if it rendered, else the reason (could not be started,
/// its exit status or signal, or the timeout).
[[nodiscard]] std::vector<std::string> run_gnuplot(const std::filesystem::path& gnuplot,
                                                   const std::vector<GnuplotJob>& jobs,
                                                   double timeout_s = default_figure_timeout_s);

}  // namespace trackline::io
