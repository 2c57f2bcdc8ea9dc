// The page of `trackline report` (output/html_report.hpp): each SVG an image (base64 in a
// data: URI, so none of its markup is in the page), a Content-Security-Policy, text escaped,
// and the tables and notes of each kind of directory. tests/cli/report_tests.cmake renders whole pages in Chromium.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "trackline/core/status.hpp"
#include "trackline/output/html_report.hpp"
#include "trackline/output/report_scenario.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/report_page.hpp"
#include "trackline/study/sweep.hpp"

namespace test_html_report {
using namespace trackline;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST(HtmlReport, EscapesTheFiveCharacters) {
  EXPECT_EQ(io::html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(io::html_escape("plain text"), "plain text");
}

TEST(HtmlReport, Base64IsRfc4648WithPadding) {
  // RFC 4648, section 10.
  EXPECT_EQ(io::base64(""), "");
  EXPECT_EQ(io::base64("f"), "Zg==");
  EXPECT_EQ(io::base64("fo"), "Zm8=");
  EXPECT_EQ(io::base64("foo"), "Zm9v");
  EXPECT_EQ(io::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(io::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(io::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(io::base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

io::ReportPage run_page() {
  io::ReportPage page;
  page.kind = io::ReportKind::run;
  page.directory = "out/<run>";
  page.data = io::Json::parse(R"({"controller": "fdo-tlc", "scenario": "a <b> & c", "status": "converged",
      "itae_we": 16.93936, "final_abs_y": null, "steps": 6000, "step": 0.01, "future_key": "kept"})");
  return page;
}

// Issue 21 item 1: a figure's SVG, whatever it holds, reaches the page only as base64 in an
// <img>'s data: URI, where a browser runs no script and loads nothing; the page forbids both
// again with its Content-Security-Policy.
TEST(HtmlReport, AHostileSvgIsAnImageAndNoneOfItsMarkupIsInThePage) {
  io::ReportPage page = run_page();
  const std::string svg =
      "<svg xmlns='http://www.w3.org/2000/svg' onload=\"document.title='x'\"><script>alert(1)</script>"
      "<a href='javascript:alert(2)'><image href='http://127.0.0.1:9/x.png'/></a>"
      "<foreignObject><iframe src='http://127.0.0.1:9/'></iframe></foreignObject></svg>\"><script>alert(3)</script>";
  page.figures = {{"route", svg, ""}};
  const std::string html = io::html_report(page);
  EXPECT_NE(html.find("<img src=\"data:image/svg+xml;base64," + io::base64(svg) + "\" alt=\"route figure\">"),
            std::string::npos);
  for (const char* markup : {"<script", "onload", "javascript:", "<image", "foreignObject", "<iframe", "alert", "<svg"})
    EXPECT_EQ(html.find(markup), std::string::npos) << markup;
  EXPECT_NE(html.find("<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
                      "style-src 'unsafe-inline'\">"),
            std::string::npos);
  EXPECT_LT(html.find("Content-Security-Policy"), html.find("<title>")) << "before anything else in the head";
}

TEST(HtmlReport, RunPageHasItsKeysUnitsAndNoScript) {
  io::ReportPage page = run_page();
  page.figures = {{"route", "<svg viewBox='0 0 1 1'><g id='a'></g></svg>", ""},
                  {"signals", "", "gnuplot is not on PATH"}};
  const std::string html = io::html_report(page);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("Run: a &lt;b&gt; &amp; c"), std::string::npos);
  EXPECT_EQ(html.find("a <b>"), std::string::npos) << "unescaped scenario name";
  EXPECT_NE(html.find("<code>out/&lt;run&gt;</code>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"k\">itae_we</td><td>16.9394</td><td class=\"k\">rad s^2</td>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>n/a</td>"), std::string::npos) << "null is n/a";
  EXPECT_NE(html.find("<td>6000</td>"), std::string::npos);
  EXPECT_NE(html.find("future_key"), std::string::npos) << "an unknown key is still shown";
  EXPECT_EQ(count(html, "<img src=\"data:image/svg+xml;base64,"), 1u);
  EXPECT_EQ(html.find("<svg"), std::string::npos) << "not inline";
  EXPECT_NE(html.find("signals: no figure.</b> gnuplot is not on PATH"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // (The one "http" is the CSP's http-equiv: no URL.)
  EXPECT_EQ(html.find("http:"), std::string::npos) << "nothing to load";
  EXPECT_EQ(html.find("https:"), std::string::npos) << "nothing to load";
  EXPECT_EQ(count(html, "http"), 1u);
  EXPECT_EQ(html.find("<details>"), std::string::npos) << "no manifest, no section";
}

// The route's pieces and corners (summary.json's `route`, M86-M87) as their own tables, not a
// JSON blob in the summary's; a route not shaped as trackline writes it is data, shown or left out.
TEST(HtmlReport, TheRoutesPiecesAndCornersAreTablesAndAMalformedOneIsData) {
  io::ReportPage page = run_page();
  page.data["route"] = io::Json::parse(R"({"pieces": [
      {"kind": "leg", "index": 0, "from": 0, "to": 1, "duration": 112.4, "iae_y": 1690.94, "rms_y": 18.78, "max_abs_y": 40},
      {"kind": "turn", "index": 1, "from": 1, "to": 1, "duration": 11.9, "iae_y": 27.4, "rms_y": 2.3, "max_abs_y": 2.75}],
      "corners": [{"waypoint": 1, "turn": 1.5707963267948966, "reached": true, "overshoot": 0.5, "time": 120}],
      "max_corner_overshoot": 0.5})");
  std::string html = io::html_report(page);
  EXPECT_NE(html.find("<h2>Per piece of the route</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"k\">leg 0 (WP0 → WP1)</td><td class=\"k\">run</td><td>112.4</td><td>1690.94</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td class=\"k\">turn at WP1</td>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td class=\"k\">WP1</td><td>90</td><td>0.5</td></tr>"), std::string::npos) << html;
  EXPECT_EQ(html.find("&quot;pieces&quot;"), std::string::npos) << "not dumped into the summary table";
  for (const char* route : {R"(5)", R"({"pieces": "x", "corners": 3})", R"({"pieces": [7, {"kind": "<q>"}]})"}) {
    page.data["route"] = io::Json::parse(route);
    html = io::html_report(page);
    EXPECT_EQ(html.find("<q>"), std::string::npos) << route;
    EXPECT_EQ(html.find("Overshoot after each corner"), std::string::npos) << route;
  }
}

TEST(HtmlReport, ManifestIsPrettyPrintedOrShownAsItIs) {
  io::ReportPage page = run_page();
  page.manifest = R"({"version":"0.1.0","files":[{"name":"<x>.csv"}]})";
  std::string html = io::html_report(page);
  EXPECT_NE(html.find("<details><summary>manifest.json</summary>"), std::string::npos);
  EXPECT_NE(html.find("{\n  &quot;version&quot;: &quot;0.1.0&quot;,"), std::string::npos) << html;
  EXPECT_NE(html.find("&lt;x&gt;.csv"), std::string::npos);
  page.manifest = "not json <at all>";
  html = io::html_report(page);
  EXPECT_NE(html.find("<pre>not json &lt;at all&gt;</pre>"), std::string::npos);
}

TEST(HtmlReport, CompareHasOneColumnPerControllerInOrder) {
  io::ReportPage page;
  page.kind = io::ReportKind::compare;
  page.data = io::Json::parse(R"({"scenario": "lawn", "controllers": {
      "tlc": {"display_name": "TLC", "status": "not_converged", "itae_we": 47.2, "csv": "tlc.csv"},
      "fdo-tlc": {"display_name": "FDO-TLC", "status": "converged", "itae_we": 4.1, "csv": "fdo-tlc.csv"}}})");
  const std::string html = io::html_report(page);
  const std::size_t tlc = html.find("<th>TLC</th>"), fdo = html.find("<th>FDO-TLC</th>");
  ASSERT_NE(tlc, std::string::npos);
  ASSERT_NE(fdo, std::string::npos);
  EXPECT_LT(tlc, fdo);
  EXPECT_NE(html.find("<td class=\"k\" title=\"int_0^Tf t |w_e| dt, w_e scored with k_m (paper eq. 64, M22)\">"
                      "itae_we</td>"),
            std::string::npos)
      << "the metric row (its doc as the title)";
  EXPECT_NE(html.find("<td>47.2</td><td>4.1</td>"), std::string::npos);
  EXPECT_EQ(html.find("tlc.csv"), std::string::npos) << "file names are not metrics";
}

TEST(HtmlReport, SweepShowsStatisticsAndTheFirstCases) {
  io::ReportPage page;
  page.kind = io::ReportKind::sweep;
  page.data = io::Json::parse(R"({"spec_hash": "abc", "cases": 12, "controllers": {
      "tlc": {"runs": 12, "failed": 1, "status": {"converged": 11, "non_finite": 1},
              "metrics": {"itae_we": {"count": 11, "mean": 19.68, "q50": null}}}}})");
  page.cases = {{"case", "controller", "reason"}, {"0", "tlc", "a, \"b\""}};
  page.case_rows = 12;
  const std::string html = io::html_report(page);
  EXPECT_NE(html.find("Sweep abc"), std::string::npos);
  EXPECT_NE(html.find("12 cases x 1 controllers"), std::string::npos);
  EXPECT_NE(html.find("<th>converged</th><th>non_finite</th>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"bad\">1</td>"), std::string::npos) << "failures stand out";
  EXPECT_NE(html.find("<th>count</th><th>mean</th><th>q50</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>11</td><td>19.68</td><td>n/a</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("The first 1 of 12 rows of cases.csv"), std::string::npos);
  EXPECT_NE(html.find("<td>a, &quot;b&quot;</td>"), std::string::npos);
}

}  // namespace test_html_report

// ---- issue 25, requirement 5: the scenario in words, the parts in use, the status explained

namespace test_html_report_scenario {
using namespace trackline;

io::ReportPage mariner_page() {
  io::ReportPage page = test_html_report::run_page();
  const io::LoadedScenario loaded = io::load_scenario(TRACKLINE_SOURCE_DIR "/scenarios/ship-mariner-sea.yaml");
  page.scenario = loaded.scenario;
  return page;
}

// The text of the element `<details class="scenario"[ open]><summary><code>KEY</code>`.
std::string details(const std::string& key, bool open) {
  return std::string("<details class=\"scenario\"") + (open ? " open" : "") + "><summary><code>" + key + "</code>";
}

TEST(HtmlReportScenario, TheMarinerRunIsSummarisedInWordsAndATable) {
  const std::string html = io::html_report(mariner_page());
  for (const char* words :
       {"The Mariner-class cargo ship (vessel.type mariner), starting at 7.72 m/s", "follows the waypoint route with",
        "(path.type waypoints, 4 waypoints", "a current of 0.5 m/s towards 90°", "waves of H_s 2 m", "sensor noise",
        "FDO-TLC steers, gains given (omega_n 0.1 rad/s, zeta 0.7, k 0.003 1/m", "fdo.beta 2",
        "run 1800 s at h = 0.05 s"})
    EXPECT_NE(html.find(words), std::string::npos) << words;
  // The NDO's and the LOS guidance's gains are other controllers'.
  EXPECT_EQ(html.find("ndo.gain 0.2"), std::string::npos);
  EXPECT_EQ(html.find("los.lookahead 322"), std::string::npos);
  // The table: the Mariner's own parameters (its rudder bound in degrees), not the Nomoto's.
  EXPECT_NE(html.find("<td class=\"k\">vessel: mariner</td><td class=\"doc\">speed 7.718 m/s, max_rudder 40°"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("K 0.707"), std::string::npos) << "the Nomoto keys are not the vessel in use";
  EXPECT_NE(html.find("<td class=\"k\">sea: waves</td>"), std::string::npos);
  EXPECT_EQ(html.find("<td class=\"k\">sea: disturbance η</td>"), std::string::npos) << "none acts";
}

TEST(HtmlReportScenario, OnlyThePartsInUseAreOpen) {
  const std::string html = io::html_report(mariner_page());
  EXPECT_NE(html.find(details("vessel.mariner", true)), std::string::npos);
  for (const char* other : {"vessel.container", "vessel.otter", "vessel (nomoto)", "path (line)", "path (circle)",
                            "path (spline)", "controller.ndo", "controller.los", "controller.pid",
                            "controller.reference", "controller.speed", "disturbance"}) {
    EXPECT_EQ(html.find(details(other, true)), std::string::npos) << other << " is open";
    EXPECT_NE(html.find(details(other, false)), std::string::npos) << other << " is not collapsed";
  }
  for (const char* used : {"path (waypoints)", "controller", "controller.fdo", "controller.model", "environment",
                           "environment.current", "environment.waves", "sensors.noise", "simulation"})
    EXPECT_NE(html.find(details(used, true)), std::string::npos) << used << " is not open";
  // Every key is still there, collapsed: the resolved scenario in full.
  EXPECT_NE(html.find("<code>vessel.container.shaft_speed</code>"), std::string::npos);
  EXPECT_NE(html.find("<code>vessel.K</code>"), std::string::npos);
}

TEST(HtmlReportScenario, TheSectionsAControllerUsesComeFromItsParams) {
  io::LoadedScenario loaded = io::load_scenario(TRACKLINE_SOURCE_DIR "/scenarios/ship-mariner-sea.yaml");
  Scenario s = loaded.scenario;
  const auto uses = [&](ControllerType type, const char* key) {
    s.controller.type = type;
    return io::controller_uses_section(s, key);
  };
  EXPECT_TRUE(uses(ControllerType::fdo_tlc, "fdo"));
  EXPECT_FALSE(uses(ControllerType::fdo_tlc, "ndo"));
  EXPECT_TRUE(uses(ControllerType::ndo_tlc, "ndo"));
  EXPECT_FALSE(uses(ControllerType::tlc, "fdo"));
  EXPECT_FALSE(uses(ControllerType::tlc, "los"));
  for (const char* key : {"los", "reference", "pid"}) EXPECT_TRUE(uses(ControllerType::los_pid, key)) << key;
  EXPECT_FALSE(uses(ControllerType::los_pid, "fdo"));
  EXPECT_FALSE(uses(ControllerType::fdo_tlc, "speed")) << "speed.type none";
  EXPECT_FALSE(uses(ControllerType::fdo_tlc, "no-such-section"));
}

TEST(HtmlReportScenario, EachStatusIsExplainedWithTheRunsOwnNumbers) {
  io::ReportPage page = mariner_page();
  page.data["status"] = "not_converged";
  page.data["tail_max_abs_y"] = 97.0197;
  page.data["final_abs_y"] = 77.27;
  std::string html = io::html_report(page);
  EXPECT_NE(html.find("<b class=\"meh\">not_converged</b>: " + std::string(status_meaning("not_converged"))),
            std::string::npos);
  EXPECT_NE(html.find("This run: max |y| over the last 10 % was 97.02 m, above the band "
                      "simulation.converged_cross_track = 1 m; the final |y| was 77.27 m."),
            std::string::npos)
      << html;
  page.data["status"] = "limit_cycle";
  page.data["tail_rudder_period"] = 35.2;
  page.data["tail_rudder_reversals_per_minute"] = 3.33;
  page.data["tail_rudder_amplitude"] = 0.6911;  // rad: 39.5971°
  page.data["tail_rudder_at_limit_share"] = 0.02;
  html = io::html_report(page);
  EXPECT_NE(html.find("the rudder reversed 3.33 times per minute"), std::string::npos) << html;
  EXPECT_NE(html.find("with period 35.2 s and amplitude 39.5971°"), std::string::npos) << html;
  EXPECT_NE(html.find("M81 calls a run with metrics.limit_cycle_reversals = 4 reversals in the window a limit cycle"),
            std::string::npos);
  // Every status a run or a case can end with has its one description.
  for (const RunStatus status : all_run_statuses) EXPECT_FALSE(status_meaning(to_string(status)).empty());
  for (const io::CaseStatus status : {io::CaseStatus::converged, io::CaseStatus::not_converged,
                                      io::CaseStatus::limit_cycle, io::CaseStatus::non_finite, io::CaseStatus::invalid})
    EXPECT_FALSE(status_meaning(io::to_string(status)).empty()) << io::to_string(status);
  EXPECT_TRUE(status_meaning("no_such_status").empty());
}

TEST(HtmlReportScenario, AnglesInTheSummaryAreInDegrees) {
  io::ReportPage page = test_html_report::run_page();
  page.data["max_abs_rudder"] = 0.6981317007977318;
  const std::string html = io::html_report(page);
  EXPECT_NE(html.find("<td class=\"k\">max_abs_rudder</td><td>40</td><td class=\"k\">°</td>"), std::string::npos)
      << html;
}

TEST(HtmlReportScenario, WithoutAScenarioThePageSaysWhyAndIsStillWritten) {
  io::ReportPage page = test_html_report::run_page();
  page.scenario_note = "manifest.json has no scenario key";
  const std::string html = io::html_report(page);
  EXPECT_NE(html.find("<b>No scenario.</b> manifest.json has no scenario key"), std::string::npos);
  EXPECT_NE(html.find("itae_we"), std::string::npos) << "the rest of the page";
  EXPECT_EQ(html.find("The scenario in full"), std::string::npos);
}

// write_report reads manifest.json's scenario with the strict reader: a malformed one is a
// note on the page, which is written whole all the same.
TEST(HtmlReportScenario, AMalformedManifestScenarioIsANote) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "trackline_report_bad_scenario";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto write = [&](const char* name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("summary.json", R"({"controller": "tlc", "scenario": "x", "status": "converged", "itae_we": 1.5})");
  for (const auto& [scenario, note] :
       {std::pair{R"("vessel: {type: no-such-vessel}")", "manifest.json's scenario could not be read"},
        std::pair{R"("vessel: [1, 2")", "manifest.json's scenario could not be read"},
        std::pair{R"(42)", "manifest.json's scenario is not a string of YAML"}}) {
    write("manifest.json",
          std::string(R"({"format": "trackline-manifest/1", "files": [], "scenario": )") + scenario + "}");
    const io::WrittenReport written = io::write_report(dir, true);
    std::ifstream in(written.file);
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("<b>No scenario.</b> " + io::html_escape(note)), std::string::npos) << scenario << html;
    EXPECT_NE(html.find("itae_we"), std::string::npos) << scenario;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace test_html_report_scenario
