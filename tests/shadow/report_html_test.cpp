// report.html of a hand-made recording: every figure of report.json with its definition, the
// data's texts escaped (a call sign "<b>&", an advice that tries to close its script), nothing
// from the network, each alert and each track embedded (thinned, gaps kept, the closest approach
// in plan at its instant), the alerts and flights by hour of day, and "no data" for a figure
// without data. Also writes the pages that report_html_browser_test.sh renders in Chromium.
#include "atc/shadow/report_html.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "atc/recording/recording_writer.hpp"
#include "atc/shadow/recorded_traffic.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"
#include "atc/simulator/geodesy.hpp"
#include "flown_tracks.hpp"
#include "recorded_conflicts.hpp"

namespace atc::shadow {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'533'102'900 * kS;  // 2018-08-01T05:55:00Z: the traffic spans 06:00
constexpr double kLevelM = 11'000.0;
constexpr simulator::LatLon kOrigin{47.0, 8.0};
const std::string kCallSign = "<b>&";
// An advice text that would end the data block and run a script if it were not escaped.
const std::string kAdviceText = kCallSign + " climb to FL370</script><script>alert(1)</script>";

// A track flying from `start` on `course_deg` at 200 m/s and `alt_m`, sampled every 4 s from 0
// to 600 s except in the gap (gap_from_s, gap_to_s).
void fly(recording::RecordingWriter& w, const std::string& id, simulator::LatLon start,
         double course_deg, double alt_m, double gap_from_s = 1e9, double gap_to_s = 1e9) {
  for (int t = 0; t <= 600; t += 4) {
    if (t > gap_from_s && t < gap_to_s) continue;
    icd::Track s;
    s.track_id = id;
    s.time_ns = kT0 + t * kS;
    const simulator::LatLon p = simulator::destination(start, course_deg, 200.0 * t);
    s.lat_deg = p.lat_deg;
    s.lon_deg = p.lon_deg;
    s.alt_m = alt_m;
    s.alt_quantum_m = 7.62;
    s.gs_mps = 200.0;
    s.track_deg = course_deg;
    w.append(s, s.time_ns, false);
  }
}

void publish(recording::RecordingWriter& w, const std::string& a, const std::string& b,
             double detected_s, double los_s, double los_end_s, icd::ConflictState state,
             double at_s) {
  ::atc::test::append_conflict(w, kT0, 0, a, b, detected_s, los_s, los_end_s, state, at_s);
}

// AAA north along a meridian and BBB south along another 3 km east of it, 200 m apart
// vertically: level with each other at 300 s, a loss around then. The call sign's track far
// from CCC, a 60 s gap in it, and an advice for that nuisance alert.
class ReportHtmlOfARecording : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("atc-shadow-html-" + std::to_string(::getpid()) + ".db");
    std::filesystem::remove(path_);
    {
      recording::RecordingWriter w(path_, {"test", "0", "", "{}", {}, kT0});
      b_start_ =
          simulator::destination(simulator::destination(kOrigin, 0.0, 120'000.0), 90.0, 3'000.0);
      fly(w, "AAA", kOrigin, 0.0, kLevelM);
      fly(w, "BBB", b_start_, 180.0, kLevelM + 200.0);
      fly(w, kCallSign, simulator::destination(kOrigin, 180.0, 100'000.0), 90.0, kLevelM, 100.0,
          160.0);
      fly(w, "CCC", simulator::destination(kOrigin, 180.0, 200'000.0), 90.0, kLevelM);
      using enum icd::ConflictState;
      publish(w, "AAA", "BBB", 216.0, 276.0, 324.0, kPredicted, 216.0);
      publish(w, "AAA", "BBB", 216.0, 276.0, 324.0, kEnded, 330.0);
      publish(w, kCallSign, "CCC", 400.0, 500.0, 520.0, kPredicted, 400.0);
      publish(w, kCallSign, "CCC", 400.0, 500.0, 520.0, kEnded, 450.0);
      icd::Advisory advice;
      advice.conflict_id = kCallSign + "~CCC";
      advice.track_a = kCallSign;
      advice.track_b = "CCC";
      advice.time_ns = kT0 + 400 * kS;
      advice.compute_us = 900;
      advice.model_id = "0123456789ab";
      icd::Resolution climb;
      climb.track_id = kCallSign;
      climb.callsign = kCallSign;
      climb.kind = icd::CommandKind::kClimb;
      climb.change = 300.0;
      climb.verified = true;
      climb.text = kAdviceText;
      advice.ranked.push_back(climb);
      w.append(advice, advice.time_ns, false);
      w.commit(kT0 + 700 * kS);
    }
    const recording::RecordingReader reader(path_);
    traffic_ = read_traffic(reader);
    settings_.minima = {9'260.0, 304.8, 30.48};
    settings_.vertical_rate_dead_band_mps = 0.762;
    report_ = evaluate(reader, settings_);
  }
  void TearDown() override {
    for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + tail);
  }
  std::string page() const {
    std::ostringstream out;
    write_report_html(out, report_, traffic_, settings_, provenance_);
    return out.str();
  }
  std::string path_;
  simulator::LatLon b_start_;
  RecordedTraffic traffic_;
  ReportSettings settings_;
  ShadowReport report_;
  const ReportProvenance provenance_{"runs/" + kCallSign + ".db", "abc123", 1.5};
};

// The text of the value cell of the figure `key`'s row.
std::string figure_value(const std::string& page, const std::string& key) {
  const std::size_t row = page.find("<tr id=\"figure-" + key + "\">");
  if (row == std::string::npos) return "(no row)";
  const std::string open = "<td class=\"value\">";
  const std::size_t from = page.find(open, row) + open.size();
  return page.substr(from, page.find("</td>", from) - from);
}

// The text of every value cell, lower case.
std::vector<std::string> figure_values(const std::string& page) {
  const std::string open = "<td class=\"value\">";
  std::vector<std::string> out;
  for (std::size_t at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
    const std::size_t from = at + open.size();
    std::string value = page.substr(from, page.find("</td>", from) - from);
    for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.push_back(value);
  }
  return out;
}

// The page's embedded data.
nlohmann::json data_of(const std::string& page) {
  const std::string open = R"(<script type="application/json" id="report-data">)";
  const std::size_t from = page.find(open);
  if (from == std::string::npos) return nullptr;
  const std::size_t to = page.find("</script>", from);
  return nlohmann::json::parse(page.substr(from + open.size(), to - from - open.size()));
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(ReportHtmlOfARecording, HoldsEveryFigureOfReportJsonWithItsValueAndTheMinima) {
  ASSERT_EQ(report_.alerts.size(), 2U);
  ASSERT_EQ(report_.count(AlertOutcome::kHit), 1U) << "AAA~BBB: 3 km and 200 m apart at 300 s";
  const std::string html = page();
  const nlohmann::ordered_json json = report_json(report_, settings_, provenance_);
  for (const auto& [key, value] : json.items()) {
    if (key == "recording" || key == "from" || key == "wall_s" || key == "model_id" ||
        key == "revision" || key == "minima" || key == "rejected_by_reason")
      continue;
    EXPECT_NE(figure_value(html, key), "(no row)") << key;
    EXPECT_NE(html.find("<code>" + key + "</code></th>"), std::string::npos) << key;
  }
  EXPECT_EQ(figure_value(html, "flights"), "4");
  EXPECT_EQ(figure_value(html, "track_samples"), "590") << "3 x 151, and 137 around the gap";
  EXPECT_EQ(figure_value(html, "alerts"), "2 (hit 1, valid 0, relevant 0, nuisance 1)");
  EXPECT_EQ(figure_value(html, "alerts_hit"), "1");
  EXPECT_EQ(figure_value(html, "alerts_nuisance"), "1");
  EXPECT_NE(html.find("<td>50.0 %</td>"), std::string::npos) << "their shares";
  EXPECT_EQ(figure_value(html, "advisories"), "1");
  EXPECT_EQ(figure_value(html, "verified_first_share"), "100.0 %");
  EXPECT_EQ(figure_value(html, "compute_us_p50"), "900 µs");
  EXPECT_EQ(figure_value(html, "lead_time_s_p50"), "60.0 s") << "lead times 60 and 100 s";
  EXPECT_NE(html.find("distinct track ids"), std::string::npos) << "the ICD's definition";
  EXPECT_NE(html.find("not over 30 s apart"), std::string::npos);
  EXPECT_NE(html.find("9260 m (5.00 NM)"), std::string::npos);
  EXPECT_NE(html.find("304.8 m (1000 ft)"), std::string::npos);
  EXPECT_NE(html.find("30.5 m (100 ft)"), std::string::npos) << "the altimetry tolerance";
  EXPECT_NE(html.find("0.762 m/s (150 ft/min)"), std::string::npos) << "the dead band";
  EXPECT_NE(html.find("<td>0123456789ab</td>"), std::string::npos) << "the model id";
  EXPECT_NE(html.find("<td>abc123</td>"), std::string::npos) << "the revision";
  EXPECT_NE(html.find("2018-08-01T05:55:00Z to 2018-08-01T06:05:00Z"), std::string::npos);
}

TEST_F(ReportHtmlOfARecording, EscapesTheDataAndLoadsNothingFromTheNetwork) {
  const std::string html = page();
  EXPECT_EQ(html.find(kCallSign), std::string::npos) << "the call sign as it is";
  EXPECT_NE(html.find("runs/&lt;b&gt;&amp;.db"), std::string::npos) << "the recording's path";
  EXPECT_NE(html.find("\\u003cb\\u003e\\u0026"), std::string::npos) << "in the embedded data";
  EXPECT_EQ(occurrences(html, "<script"), 2U) << "the data block and the script, nothing more";
  EXPECT_EQ(occurrences(html, "</script>"), 2U);
  const nlohmann::json data = data_of(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data.at("alerts").at(1).at("advice").at("text"), kAdviceText) << "read back as it was";
  for (const char* remote : {"http://", "https://", "src=\"//", "href=\"//", "url("})
    EXPECT_EQ(html.find(remote), std::string::npos) << remote;
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos) << "the page may load nothing";
  EXPECT_NE(html.find("document.body.dataset.rendered = \"ok\""), std::string::npos);
}

TEST_F(ReportHtmlOfARecording, EmbedsEachAlertAndEachTrackThinnedWithItsGaps) {
  const nlohmann::json data = data_of(page());
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data.at("epoch_ms"), kT0 / 1'000'000);
  const nlohmann::json& tracks = data.at("tracks");
  ASSERT_EQ(tracks.size(), traffic_.tracks.size());
  const nlohmann::json& alerts = data.at("alerts");
  ASSERT_EQ(alerts.size(), report_.alerts.size());
  for (std::size_t i = 0; i < alerts.size(); ++i) {
    const Alert& a = report_.alerts[i].alert;
    EXPECT_EQ(alerts[i].at("id"), a.conflict_id);
    EXPECT_EQ(alerts[i].at("outcome"), to_string(report_.alerts[i].outcome));
    EXPECT_EQ(tracks.at(alerts[i].at("a").get<std::size_t>()).at("id"), a.track_a);
    EXPECT_EQ(tracks.at(alerts[i].at("b").get<std::size_t>()).at("id"), a.track_b);
    EXPECT_DOUBLE_EQ(alerts[i].at("from").get<double>(), a.detected_s - 120.0);
  }
  const nlohmann::json& hit = alerts.at(0);
  EXPECT_EQ(hit.at("id"), "AAA~BBB");
  EXPECT_DOUBLE_EQ(hit.at("to").get<double>(), 328.0 + 120.0)
      << "120 s after its end: the newest track when its ENDED was received";
  EXPECT_TRUE(hit.at("advice").is_null());
  EXPECT_TRUE(hit.at("cause").is_null()) << "a hit has no nuisance cause";
  // Level with each other at 300 s, a sample of both: the chord between those samples.
  const simulator::LatLon a_at = simulator::destination(kOrigin, 0.0, 60'000.0);
  const simulator::LatLon b_at = simulator::destination(b_start_, 180.0, 60'000.0);
  EXPECT_DOUBLE_EQ(hit.at("plan").at("t").get<double>(), 300.0);
  EXPECT_NEAR(hit.at("plan").at("h").get<double>(), test::chord_m(a_at, b_at), 0.5);
  EXPECT_NEAR(hit.at("plan").at("v").get<double>(), 200.0, 0.5);
  const nlohmann::json& nuisance = alerts.at(1);
  ASSERT_TRUE(report_.alerts.at(1).nuisance_cause.has_value());
  EXPECT_EQ(nuisance.at("cause"), to_string(*report_.alerts.at(1).nuisance_cause));
  EXPECT_EQ(nuisance.at("advice").at("kind"), "CMD_CLIMB");
  EXPECT_EQ(nuisance.at("advice").at("verified"), true);
  // The call sign's track: a point at least every 10 s, its 60 s gap kept as it was.
  const nlohmann::json& t = tracks.at(0).at("t");
  ASSERT_EQ(tracks.at(0).at("id"), kCallSign);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 600.0);
  EXPECT_EQ(t.size(), 13U + 1U + 56U) << "8 s apart to 96 s, 100 s, 160 s, then 8 s apart";
  int gaps = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i].get<double>() - t[i - 1].get<double>();
    if (dt > 10.0) {
      ++gaps;
      EXPECT_EQ(t[i - 1], 100.0);
      EXPECT_EQ(t[i], 160.0);
    }
  }
  EXPECT_EQ(gaps, 1);
}

TEST_F(ReportHtmlOfARecording, CountsTheAlertsAndTheFlightsByHourOfDay) {
  const nlohmann::json hours = data_of(page()).at("hours");
  for (std::size_t h = 0; h < 24; ++h) {
    // AAA~BBB detected at 05:58:36, the other at 06:01:40; all four flew from 05:55 to 06:05.
    const bool flown = h == 5 || h == 6;
    EXPECT_EQ(hours.at("alerts").at(h), flown ? 1 : 0) << h;
    EXPECT_EQ(hours.at("flights").at(h), flown ? 4 : 0) << h;
  }
}

TEST(ReportHtml, SaysNoDataWhereAFigureHasNone) {
  std::ostringstream out;
  write_report_html(out, ShadowReport{}, RecordedTraffic{}, ReportSettings{},
                    {"empty.db", "abc123", 0.0});
  const std::string html = out.str();
  for (const char* key : {"lead_time_s_p50", "alert_duration_s_p50", "alerts_per_flight_hour",
                          "verified_first_share", "compute_us_p50", "compute_us_p99"})
    EXPECT_EQ(figure_value(html, key), "no data") << key;
  EXPECT_EQ(figure_value(html, "alerts"), "0 (hit 0, valid 0, relevant 0, nuisance 0)");
  EXPECT_NE(html.find("<tr><th>Model id</th><td>no data</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>Traffic (UTC)</th><td>no data</td></tr>"), std::string::npos);
  const std::vector<std::string> values = figure_values(html);
  EXPECT_EQ(values.size(), 22U) << "18 figures and the 4 outcomes";
  EXPECT_EQ(figure_value(html, "nuisance_by_cause"),
            "vertical_rate 0, turn 0, adjacent_levels 0, straight_line 0");
  for (const std::string& value : values) {
    EXPECT_EQ(value.find("nan"), std::string::npos) << value;
    EXPECT_EQ(value.find("inf"), std::string::npos) << value;
  }
  const nlohmann::json data = data_of(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_TRUE(data.at("alerts").empty());
  EXPECT_TRUE(data.at("tracks").empty());
}

// The pages that report_html_browser_test.sh renders: this recording's, and an empty one's. In
// $ATC_REPORT_HTML_DIR when set, else in a directory of this test's own, removed after.
// Two copies judged by hand: one detected 400 s ahead, one missed.
ShiftedConflicts two_copies(const ShadowReport& report) {
  ShiftedConflicts shifted;
  for (const char* outcome : {"detected", "missed"}) {
    ShiftedConflict c;
    c.copy.copy_id = std::string("~") + outcome;
    c.copy.original_id = "4B1A2C";
    c.copy.met_id = "<met>";
    c.copy.crossing_deg = 90.0;
    c.copy.target_cpa_m = 2'000.0;
    c.copy.loss_time_ns = report.epoch_ns + 500 * kS;
    c.loss = Loss{"<met>~~" + std::string(outcome), 500.0, 540.0, 1'900.0, 30.0};

    c.closest_h_m = 1'900.0;
    if (std::string(outcome) == "detected") {
      c.detected_s = 100.0;
      c.outcome = ShiftedOutcome::kDetected;
    } else {
      c.outcome = ShiftedOutcome::kMissed;
    }
    shifted.copies.push_back(c);
  }
  shifted.conflicts = 2;
  shifted.detected = 1;
  shifted.missed = 1;
  shifted.lead_time_s_p50 = 400.0;
  return shifted;
}

TEST_F(ReportHtmlOfARecording, ShowsTheTimeShiftedConflictsApartOnlyWhenThereAreAny) {
  EXPECT_EQ(page().find("Time-shifted conflicts"), std::string::npos);
  report_.shifted = two_copies(report_);
  const std::string html = page();
  EXPECT_EQ(figure_value(html, "shifted_copies"), "2");
  EXPECT_EQ(figure_value(html, "shifted_detected"), "1 (50.0 %)");
  EXPECT_EQ(figure_value(html, "shifted_missed"), "1");
  EXPECT_EQ(figure_value(html, "shifted_lead_time_s_p50"), "400.0 s");
  const std::size_t table = html.find("<table id=\"shifted-table\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = html.substr(table, html.find("</table>", table) - table);
  EXPECT_EQ(occurrences(rows, "<tr><td>"), 2U);
  EXPECT_NE(
      rows.find("<td>~detected</td><td>4B1A2C</td><td>&lt;met&gt;</td><td>90</td><td>2.0</td>"),
      std::string::npos)
      << "escaped, in the table's order";
  EXPECT_NE(rows.find("<td>400</td><td>detected</td>"), std::string::npos);
  EXPECT_NE(rows.find("<td></td><td></td><td>missed</td>"), std::string::npos);
  EXPECT_EQ(rows.find("(planned)"), std::string::npos) << "both losses happened";
}

TEST_F(ReportHtmlOfARecording, WritesThePagesForTheBrowserTest) {
  const char* wanted = std::getenv("ATC_REPORT_HTML_DIR");
  const std::filesystem::path dir = wanted != nullptr ? wanted : path_ + ".pages";
  std::filesystem::create_directories(dir);
  {
    std::ofstream sample(dir / "sample.html");
    report_.shifted = two_copies(report_);
    sample << page();
    std::ofstream empty(dir / "empty.html");
    write_report_html(empty, ShadowReport{}, RecordedTraffic{}, ReportSettings{},
                      {"empty.db", "abc123", 0.0});
  }
  EXPECT_GT(std::filesystem::file_size(dir / "sample.html"), 20'000U);
  EXPECT_GT(std::filesystem::file_size(dir / "empty.html"), 10'000U);
  if (wanted == nullptr) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace atc::shadow
