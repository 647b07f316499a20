// report.html: the figures as plain HTML, the traffic and the alerts as embedded JSON that an
// inline script draws.
#include "atc/shadow/report_html.hpp"

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/icd/names.hpp"
#include "atc/icd/utc_time.hpp"
#include "atc/simulator/units.hpp"

namespace atc::shadow {
namespace {

/// The alert views draw one point of each track per this many seconds...
constexpr double kViewStepS = 10.0;
/// ...from this long before detection to this long after the later of the end and the loss.
constexpr double kViewMarginS = 120.0;
/// The map draws every third of those points (one per 30 s): enough for the shape of a day.
constexpr int kMapStride = 3;

struct OutcomeStyle {
  AlertOutcome outcome;
  std::string_view colour;
};
/// The outcomes in the ICD's order, each with the colour the map, the table and the legend use.
constexpr std::array<OutcomeStyle, 4> kOutcomes{{{AlertOutcome::kHit, "#c62828"},
                                                 {AlertOutcome::kValid, "#ef6c00"},
                                                 {AlertOutcome::kRelevant, "#1565c0"},
                                                 {AlertOutcome::kNuisance, "#8d8d8d"}}};

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (c == '\'')
      out += "&#39;";
    else
      out += c;
  }
  return out;
}

/// `data` as the text of a <script type="application/json"> block: '<', '>' and '&' (which JSON
/// has only inside strings) as \u escapes, so that no text of the data can close the block; bytes
/// that are not UTF-8 replaced, not thrown on.
std::string script_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string percent(double share) { return fixed(100.0 * share, 1) + " %"; }

std::string or_no_data(const std::optional<double>& v, int decimals, std::string_view unit) {
  return v ? fixed(*v, decimals) + std::string(unit) : "no data";
}

/// v to `decimals` decimals, as many as the page needs: divided (not multiplied) back, so that the
/// result is the double nearest the decimal and JSON writes it with no more digits.
double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

std::string utc(const ShadowReport& r, double t_s) {
  return icd::format_utc(r.epoch_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9)));
}

/// The indices of the samples of `s` that the page draws: the first, the last, and each one
/// without which two kept neighbours would be more than step_s apart. Kept neighbours are then
/// never farther apart than step_s or the samples' own gap, so a gap over max_gap_s stays one.
std::vector<std::size_t> thinned(const std::vector<FlownSample>& s, double step_s) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (kept.empty() || i + 1 == s.size() || s[i + 1].t_s - s[kept.back()].t_s > step_s)
      kept.push_back(i);
  return kept;
}

nlohmann::json track_json(const FlownTrack& track) {
  nlohmann::json t = nlohmann::json::array(), lat = t, lon = t, alt = t;
  for (const std::size_t i : thinned(track.samples, kViewStepS)) {
    const FlownSample& s = track.samples[i];
    t.push_back(rounded(s.t_s, 1));
    lat.push_back(rounded(s.position.lat_deg, 4));  // 11 m: finer than a pixel of any view
    lon.push_back(rounded(s.position.lon_deg, 4));
    alt.push_back(std::round(s.alt_m));
  }
  return {{"id", track.id}, {"t", t}, {"lat", lat}, {"lon", lon}, {"alt", alt}};
}

/// The UTC hour of day (0..23) at t_s from epoch_ns.
std::size_t hour_of_day(std::int64_t epoch_ns, double t_s) {
  constexpr std::int64_t kHourNs = 3'600'000'000'000;
  const std::int64_t at_ns = epoch_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9));
  const std::int64_t hours = at_ns / kHourNs - (at_ns % kHourNs < 0 ? 1 : 0);
  return static_cast<std::size_t>(((hours % 24) + 24) % 24);
}

/// The alerts detected in each UTC hour of day, and the flights seen (a sample) in it.
nlohmann::json hours_json(const ShadowReport& report, const RecordedTraffic& traffic) {
  std::array<std::uint64_t, 24> alerts{}, flights{};
  for (const JudgedAlert& j : report.alerts)
    ++alerts[hour_of_day(report.epoch_ns, j.alert.detected_s)];
  for (const FlownTrack& track : traffic.tracks) {
    std::bitset<24> seen;
    for (const FlownSample& s : track.samples) seen.set(hour_of_day(traffic.epoch_ns, s.t_s));
    for (std::size_t h = 0; h < 24; ++h)
      if (seen[h]) ++flights[h];
  }
  return {{"alerts", alerts}, {"flights", flights}};
}

/// The samples of `track` within [from_s, to_s].
FlownTrack within(const FlownTrack& track, double from_s, double to_s) {
  const auto& s = track.samples;
  const auto first = std::lower_bound(s.begin(), s.end(), from_s,
                                      [](const FlownSample& x, double t) { return x.t_s < t; });
  const auto last = std::upper_bound(first, s.end(), to_s,
                                     [](double t, const FlownSample& x) { return t < x.t_s; });
  return {track.id, track.alt_quantum_m, {first, last}};
}

/// The pair's closest approach in plan over their samples in [from_s, to_s]: the first whole
/// second of their smallest horizontal distance whatever their vertical one (begin_s, min_h_m,
/// min_v_m), nullopt if they were never both known then. Found by the ground truth itself, so
/// that its grid, interpolation and chord are the losses': the smallest distance is
/// closest_approach()'s under a vertical minimum that every pair is within, its instant the first
/// loss under a horizontal minimum 1 cm wider than that distance.
std::optional<Loss> closest_in_plan(const FlownTrack& a, const FlownTrack& b, double from_s,
                                    double to_s, double max_gap_s) {
  constexpr double kAnyDistance = std::numeric_limits<double>::infinity();
  const std::vector<FlownTrack> pair{within(a, from_s, to_s), within(b, from_s, to_s)};
  const PairApproach closest =
      closest_approach(pair[0], pair[1], {kAnyDistance, kAnyDistance, 0.0}, 1.0, max_gap_s);
  if (!closest.min_h_m) return std::nullopt;
  const std::vector<Loss> at =
      losses_of(pair, {*closest.min_h_m + 0.01, kAnyDistance, 0.0}, 1.0, max_gap_s);
  if (at.empty()) return std::nullopt;
  return at.front();
}

nlohmann::json or_null(const std::optional<double>& v, int decimals) {
  return v ? nlohmann::json(rounded(*v, decimals)) : nlohmann::json(nullptr);
}

nlohmann::json alert_json(const JudgedAlert& j, const RecordedTraffic& traffic,
                          const ReportSettings& settings) {
  const Alert& a = j.alert;
  const std::optional<std::size_t> ia = track_index(traffic, a.track_a);
  const std::optional<std::size_t> ib = track_index(traffic, a.track_b);
  const double from_s = a.detected_s - kViewMarginS;
  const double to_s =
      std::max(a.ended ? a.ended_s : a.last_los_end_s, a.predicted_loss_s) + kViewMarginS;
  nlohmann::json plan = nullptr;
  if (ia && ib)
    if (const std::optional<Loss> c = closest_in_plan(traffic.tracks[*ia], traffic.tracks[*ib],
                                                      from_s, to_s, settings.max_gap_s))
      plan = {{"t", c->begin_s}, {"h", rounded(c->min_h_m, 0)}, {"v", rounded(c->min_v_m, 0)}};
  nlohmann::json manoeuvres = nlohmann::json::array();
  for (const AlertManoeuvre& m : j.manoeuvres)
    manoeuvres.push_back({{"track", m.track_id},
                          {"kind", to_string(m.manoeuvre.kind)},
                          {"begin", rounded(m.manoeuvre.begin_s, 1)},
                          {"seen", rounded(m.manoeuvre.seen_s, 1)},
                          {"change", rounded(m.manoeuvre.change, 1)}});
  nlohmann::json advice = nullptr;
  if (j.advice)
    advice = {{"track", j.advice->track_id},
              {"kind", icd::idl_name(j.advice->kind)},
              {"text", j.advice->text},
              {"verified", j.advice->verified},
              {"agrees", j.advice_agrees ? nlohmann::json(*j.advice_agrees) : nullptr}};
  const auto index = [](const std::optional<std::size_t>& i) {
    return i ? nlohmann::json(*i) : nlohmann::json(nullptr);
  };
  return {{"id", a.conflict_id},
          {"track_a", a.track_a},
          {"track_b", a.track_b},
          {"a", index(ia)},
          {"b", index(ib)},
          {"detected", rounded(a.detected_s, 1)},
          {"loss", rounded(a.predicted_loss_s, 1)},
          {"end", a.ended ? nlohmann::json(rounded(a.ended_s, 1)) : nullptr},
          {"from", rounded(from_s, 1)},
          {"to", rounded(to_s, 1)},
          {"outcome", to_string(j.outcome)},
          {"cause", j.nuisance_cause ? nlohmann::json(to_string(*j.nuisance_cause)) : nullptr},
          {"single_update", j.single_update},
          {"raised", a.raised},
          {"closest_h", or_null(j.closest.min_h_m, 0)},
          {"closest_v", or_null(j.closest.min_v_m, 0)},
          {"plan", plan},
          {"manoeuvres", manoeuvres},
          {"advice", advice}};
}

nlohmann::json page_data(const ShadowReport& report, const RecordedTraffic& traffic,
                         const ReportSettings& settings) {
  nlohmann::json tracks = nlohmann::json::array(), alerts = nlohmann::json::array();
  for (const FlownTrack& t : traffic.tracks) tracks.push_back(track_json(t));
  for (const JudgedAlert& j : report.alerts) alerts.push_back(alert_json(j, traffic, settings));
  nlohmann::json colours;
  for (const OutcomeStyle& o : kOutcomes) colours[std::string(to_string(o.outcome))] = o.colour;
  return {{"epoch_ms", report.epoch_ns / 1'000'000},
          {"horizontal_m", settings.minima.horizontal_m},
          {"max_gap_s", settings.max_gap_s},
          {"map_stride", kMapStride},
          {"outcome_colours", colours},
          {"hours", hours_json(report, traffic)},
          {"tracks", tracks},
          {"alerts", alerts}};
}

std::string swatch(std::string_view colour) {
  return R"(<span class="swatch" style="background:)" + std::string(colour) + R"("></span>)";
}

std::string metres_and_feet(double m) {
  return fixed(m, 1) + " m (" + fixed(simulator::m_to_ft(m), 0) + " ft)";
}

/// The ICD's definition of each outcome, with the thresholds the evaluation used.
std::string outcome_definition(AlertOutcome outcome) {
  switch (outcome) {
    case AlertOutcome::kHit:
      return "an actual loss of the pair starts in the window (detection to the last published "
             "end of loss plus " +
             fixed(kHitAfterS, 0) + " s), or is in progress at detection";
    case AlertOutcome::kValid:
      return "a manoeuvre of either aircraft began after detection and within the window, and "
             "the pair flown straight on from each one's last sample at or before its "
             "beginning, by the state-based detector, loses separation in the window";
    case AlertOutcome::kRelevant:
      return "the pair came within 1.5 x the horizontal minimum while vertically within the "
             "test's threshold, in the window";
    case AlertOutcome::kNuisance:
      return "none of the above";
  }
  return "";
}

struct Figure {
  std::string_view key;  ///< report.json's
  std::string_view name;
  std::string value;
  std::string definition;  ///< docs/ICD.md's
};

std::vector<Figure> figures(const ShadowReport& r, const ReportSettings& settings) {
  const auto count = [](std::uint64_t n) { return std::to_string(n); };
  const std::string gap = fixed(settings.max_gap_s, 0) + " s";
  std::string by_outcome, by_reason;
  for (const OutcomeStyle& o : kOutcomes)
    by_outcome += (by_outcome.empty() ? "" : ", ") + std::string(to_string(o.outcome)) + " " +
                  count(r.count(o.outcome));
  for (const auto& [reason, n] : r.rejected_by_reason)
    by_reason += (by_reason.empty() ? "" : ", ") + reason + " " + count(n);
  const std::string alerts = count(r.alerts.size()) + " (" + by_outcome + ")";
  std::string by_cause;
  for (const NuisanceCause c : kNuisanceCauses)
    by_cause +=
        (by_cause.empty() ? "" : ", ") + std::string(to_string(c)) + " " + count(r.nuisances(c));
  const std::string rejected =
      count(r.rejected_samples) + (by_reason.empty() ? "" : " (" + by_reason + ")");
  const ManoeuvreRules rules;
  return {
      {"flights", "Flights", count(r.flights), "distinct track ids"},
      {"track_samples", "Track samples", count(r.track_samples),
       "the recording's track rows that are not disposes"},
      {"flight_hours", "Flight hours", fixed(r.flight_hours, 1),
       "the tracks' time between samples not over " + gap + " apart"},
      {"actual_losses", "Actual losses", count(r.actual_losses.size()),
       "maximal runs of seconds at which a pair is in loss by the separation test, each track's "
       "positions interpolated linearly to the whole seconds between its samples (two samples "
       "more than " +
           gap + " apart not bridged)"},
      {"alerts", "Alerts", alerts,
       "a conflict id from its first publication (PREDICTED or RESOLVING) to its ENDED one (or a "
       "dispose); the same pair raised again within " +
           fixed(kRaisedAgainS, 0) + " s of its end is the same alert; outcomes below"},
      {"alerts_single_update", "Single-update alerts", count(r.single_update_alerts()),
       "alerts that ended before either aircraft's next sample after their detection"},
      {"nuisance_by_cause", "Nuisance alerts by cause", by_cause,
       "the first that holds: vertical_rate (either aircraft climbing or descending at "
       "detection), turn (either turned in the alert's window), adjacent_levels (both level on "
       "different levels), straight_line (both level at one level, flying straight)"},
      {"missed_losses", "Missed losses", count(r.missed_losses),
       "actual losses with no alert of their pair detected at least " +
           fixed(settings.min_warning_s, 0) +
           " s before they began and not ended by then (a late alert is a hit and its loss is "
           "also missed)"},
      {"lead_time_s_p50", "Lead time, median", or_no_data(r.lead_time_s_p50, 1, " s"),
       "predicted loss minus detection, over the alerts (nearest rank)"},
      {"alert_duration_s_p50", "Alert duration, median",
       or_no_data(r.alert_duration_s_p50, 1, " s"),
       "end minus detection of the alerts that ended (nearest rank)"},
      {"alerts_per_flight_hour", "Alerts per flight hour",
       r.flight_hours > 0.0 ? fixed(static_cast<double>(r.alerts.size()) / r.flight_hours, 2)
                            : "no data",
       "alerts divided by flight hours"},
      {"alerts_with_manoeuvre", "Alerts with a manoeuvre", count(r.alerts_with_manoeuvre()),
       "alerts with a manoeuvre of either aircraft seen within " +
           fixed(settings.manoeuvre_within_s, 0) +
           " s of detection: from a value held steady for " + fixed(rules.steady_for_s, 0) +
           " s, a level change of more than " + fixed(rules.level_change_m, 0) +
           " m, a heading change of more than " + fixed(rules.turn_deg, 0) +
           " degrees, a ground-speed change of more than " +
           fixed(simulator::mps_to_kt(rules.speed_change_mps), 0) +
           " kt (intent unknown without flight plans)"},
      {"advisories", "Advisories", count(r.advisories),
       "alerts with an advisory publication of their conflict id (not ENDED) after the end of "
       "the id's previous alert and not after their own end; the first such is the alert's "
       "first advice"},
      {"advised_agrees", "Advice agreement", count(r.advised_agrees),
       "alerts whose first-ranked resolution names the aircraft of the first manoeuvre seen and "
       "its kind (climb or descend as the level changed, speed up or slow down as the ground "
       "speed did, a direct-to or the offset's side for a turn)"},
      {"verified_first_share", "Verified first",
       r.advisories > 0 ? percent(r.verified_first_share) : "no data",
       "the share of the advisories whose first-ranked resolution is verified"},
      {"compute_us_p50", "Compute time, median", or_no_data(r.compute_us_p50, 0, " µs"),
       "the first advisory publications' compute time (nearest rank)"},
      {"compute_us_p99", "Compute time, 99th percentile", or_no_data(r.compute_us_p99, 0, " µs"),
       "the first advisory publications' compute time (nearest rank)"},
      {"rejected_samples", "Rejected samples", rejected,
       "the sums over the programs' (instances') last health samples"},
  };
}

constexpr std::string_view kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.6em; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border-bottom: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; }
th, td { vertical-align: top; }
td.value { white-space: nowrap; font-weight: bold; }
code { color: #666; font-size: 0.85em; }
.swatch { display: inline-block; width: 0.8em; height: 0.8em; border-radius: 50%; }
.swatch { margin-right: 0.3em; }
.plots { display: flex; flex-wrap: wrap; gap: 1.5em; }
figure { margin: 0; } figcaption { font-size: 0.85em; color: #555; max-width: 700px; }
canvas { border: 1px solid #ccc; background: #fff; }
.alerts { display: flex; gap: 1.5em; align-items: flex-start; }
.alert-list { flex: 1; min-width: 0; max-height: 960px; overflow: auto; }
#alert-table td:nth-child(-n+7) { white-space: nowrap; }
#alert-table tbody tr { cursor: pointer; } #alert-table tbody tr:hover { background: #f2f6fb; }
#alert-table tr.chosen { background: #dde8f6; }
#alert-detail { font-size: 0.9em; } #alert-detail dt { font-weight: bold; margin-top: 0.3em; }
#alert-detail dd { margin-left: 1em; }
)css";

// The script draws what the JSON block holds; it ends by setting the rendered marker, so that a
// page whose drawing failed anywhere is told apart from one that drew everything.
constexpr std::string_view kScript = R"js(
"use strict";
const report = JSON.parse(document.getElementById("report-data").textContent);
const FT = 0.3048, NM = 1852, EARTH_KM = 6371.0088, RAD = Math.PI / 180;
const PAIR_COLOURS = ["#1565c0", "#ad1457"];  // aircraft a, b of an alert

function utc(t_s) { return new Date(report.epoch_ms + t_s * 1000).toISOString().slice(11, 19); }
function distance(m) { return (m / 1000).toFixed(1) + " km (" + (m / NM).toFixed(1) + " NM)"; }
function height(m) { return Math.round(m) + " m (" + Math.round(m / FT) + " ft)"; }

// The round step (1, 2 or 5 times a power of ten) that cuts `range` into about `count` parts.
function roundStep(range, count) {
  if (!(range > 0)) return 1;
  const rough = range / count, power = Math.pow(10, Math.floor(Math.log10(rough)));
  return [1, 2, 5, 10].map(m => m * power).find(s => s >= rough);
}

// The multiples of `step` in [lo, hi], shifted by `offset`.
function multiples(lo, hi, step, offset) {
  const out = [];
  for (let v = Math.ceil((lo - offset) / step) * step + offset; v <= hi + step * 1e-9; v += step)
    out.push(v);
  return out;
}

// [min, max] of `values`: a loop, as Math.min(...values) fails on some 100,000 values.
function extent(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) {
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  return [lo, hi];
}

function ticks(lo, hi, count) { return multiples(lo, hi, roundStep(hi - lo, count), 0); }

// Ticks of data time (s from t = 0) on whole minutes or seconds of the clock, for about 6 labels.
function timeTicks(from, to) {
  const step = [10, 30, 60, 120, 300, 600, 1800, 3600].find(s => s >= (to - from) / 6) || 7200;
  return multiples(from, to, step, -(report.epoch_ms / 1000) % step);
}

// A plotting area on `canvas`: ranges mapped to pixels (y up), axes with ticks drawn. `equal`
// widens one range so that a unit is as long on both axes (plan views).
function plot(canvas, x, y, o) {
  const ctx = canvas.getContext("2d"), W = canvas.width, H = canvas.height;
  const m = {l: 64, r: o.y2 ? 64 : 16, t: 22, b: 40};
  const w = W - m.l - m.r, h = H - m.t - m.b;
  x = x[1] > x[0] ? x.slice() : [x[0] - 1, x[0] + 1];
  y = y[1] > y[0] ? y.slice() : [y[0] - 1, y[0] + 1];
  if (o.equal) {
    const scale = Math.max((x[1] - x[0]) / w, (y[1] - y[0]) / h);
    const cx = (x[0] + x[1]) / 2, cy = (y[0] + y[1]) / 2;
    x = [cx - scale * w / 2, cx + scale * w / 2];
    y = [cy - scale * h / 2, cy + scale * h / 2];
  }
  const px = v => m.l + (v - x[0]) / (x[1] - x[0]) * w;
  const py = v => m.t + h - (v - y[0]) / (y[1] - y[0]) * h;
  const y2 = o.y2 && (o.y2[1] > o.y2[0] ? o.y2 : [o.y2[0], o.y2[0] + 1]);
  const py2 = v => m.t + h - (v - y2[0]) / (y2[1] - y2[0]) * h;
  ctx.clearRect(0, 0, W, H);
  ctx.font = "11px sans-serif";
  ctx.strokeStyle = "#999";
  ctx.strokeRect(m.l, m.t, w, h);
  ctx.fillStyle = "#444";
  ctx.textAlign = "center";
  for (const v of o.xTicks || ticks(x[0], x[1], 6)) {
    if (v < x[0] || v > x[1]) continue;
    ctx.fillText(o.xLabel(v), px(v), m.t + h + 14);
  }
  ctx.fillText(o.xTitle, m.l + w / 2, H - 6);
  ctx.textAlign = "right";
  for (const v of ticks(y[0], y[1], 5)) ctx.fillText(o.yLabel(v), m.l - 6, py(v) + 4);
  ctx.textAlign = "left";
  ctx.fillText(o.yTitle, 4, 12);
  if (y2) {
    for (const v of ticks(y2[0], y2[1], 5)) ctx.fillText(o.y2Label(v), m.l + w + 6, py2(v) + 4);
    ctx.textAlign = "right";
    ctx.fillText(o.y2Title, W - 4, 12);
  }
  ctx.save();
  ctx.beginPath();
  ctx.rect(m.l, m.t, w, h);
  ctx.clip();
  return {ctx, px, py, py2, x, y, done: () => ctx.restore()};
}

function noData(canvas) {
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.font = "14px sans-serif";
  ctx.fillStyle = "#888";
  ctx.textAlign = "center";
  ctx.fillText("no data", canvas.width / 2, canvas.height / 2);
}

// The index of the first of the ascending `t` at or after t_s.
function firstAtOrAfter(t, t_s) {
  let lo = 0, hi = t.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (t[mid] < t_s) lo = mid + 1; else hi = mid;
  }
  return lo;
}

// Track k at t_s, interpolated linearly between its points; null outside it or in a gap.
function positionAt(k, t_s) {
  const tr = report.tracks[k], i = firstAtOrAfter(tr.t, t_s);
  if (i === tr.t.length) return null;
  if (tr.t[i] === t_s) return {lat: tr.lat[i], lon: tr.lon[i], alt: tr.alt[i]};
  if (i === 0 || tr.t[i] - tr.t[i - 1] > report.max_gap_s) return null;
  const f = (t_s - tr.t[i - 1]) / (tr.t[i] - tr.t[i - 1]);
  const mix = v => v[i - 1] + (v[i] - v[i - 1]) * f;
  return {lat: mix(tr.lat), lon: mix(tr.lon), alt: mix(tr.alt)};
}

// Equirectangular km about (lat0, lon0), scaled by cos(lat0): true to scale near it.
function projection(lat0, lon0) {
  const k = Math.cos(lat0 * RAD);
  return p => ({x: (p.lon - lon0) * RAD * EARTH_KM * k, y: (p.lat - lat0) * RAD * EARTH_KM});
}

// Strokes track k's points from index i0 to i1 (exclusive) through xy(point), every `stride`th
// (the ends always), the line broken at gaps over max_gap_s.
function strokeTrack(ctx, k, i0, i1, stride, xy) {
  const tr = report.tracks[k];
  ctx.beginPath();
  for (let i = i0; i < i1; ++i) {
    const gapBefore = i > i0 && tr.t[i] - tr.t[i - 1] > report.max_gap_s;
    const gapAfter = i + 1 < i1 && tr.t[i + 1] - tr.t[i] > report.max_gap_s;
    if (!(i === i0 || gapBefore || gapAfter || i + 1 === i1 || (i - i0) % stride === 0)) continue;
    const p = xy({lat: tr.lat[i], lon: tr.lon[i], alt: tr.alt[i], t: tr.t[i]});
    if (i === i0 || gapBefore) ctx.moveTo(p.x, p.y); else ctx.lineTo(p.x, p.y);
  }
  ctx.stroke();
}

// An arrowhead at `to`, pointing away from `from` (screen points): which way a track went.
function arrowHead(ctx, from, to, colour) {
  const angle = Math.atan2(to.y - from.y, to.x - from.x), size = 9;
  ctx.beginPath();
  ctx.moveTo(to.x, to.y);
  for (const side of [-1, 1])
    ctx.lineTo(to.x - size * Math.cos(angle + side * 0.4),
               to.y - size * Math.sin(angle + side * 0.4));
  ctx.closePath();
  ctx.fillStyle = colour;
  ctx.fill();
}

function dot(ctx, x, y, r, colour, filled) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  if (filled) {
    ctx.fillStyle = colour;
    ctx.fill();
  } else {
    ctx.strokeStyle = colour;
    ctx.stroke();
  }
}

function drawHours(canvas) {
  const hours = report.hours;
  const top = Math.max(1, extent(hours.alerts)[1]), flights = Math.max(1, extent(hours.flights)[1]);
  const hourTicks = Array.from({length: 13}, (_, i) => 2 * i);
  const p = plot(canvas, [0, 24], [0, top * 1.1], {
    y2: [0, flights * 1.1], xTicks: hourTicks, xLabel: v => String(v).padStart(2, "0"),
    xTitle: "hour of day (UTC)", yLabel: String, yTitle: "alerts", y2Label: String,
    y2Title: "flights seen"});
  hours.alerts.forEach((n, h) => {
    p.ctx.fillStyle = "#c8a2a2";
    p.ctx.fillRect(p.px(h + 0.1), p.py(n), p.px(h + 0.9) - p.px(h + 0.1), p.py(0) - p.py(n));
  });
  p.ctx.strokeStyle = "#333";
  p.ctx.beginPath();
  hours.flights.forEach((n, h) => {
    if (h === 0) p.ctx.moveTo(p.px(h + 0.5), p.py2(n)); else p.ctx.lineTo(p.px(h + 0.5), p.py2(n));
  });
  p.ctx.stroke();
  p.done();
}

function drawLeadTimes(canvas) {
  const lead = report.alerts.map(a => a.loss - a.detected);
  if (!lead.length) return noData(canvas);
  const [lo, hi] = extent(lead);
  const width = Math.max(10, roundStep(hi - lo, 20));
  const first = Math.floor(lo / width) * width, bins = Math.floor((hi - first) / width) + 1;
  const counts = new Array(bins).fill(0);
  for (const v of lead) ++counts[Math.min(bins - 1, Math.floor((v - first) / width))];
  const p = plot(canvas, [first, first + bins * width], [0, extent(counts)[1] * 1.1], {
    xLabel: String,
    xTitle: "lead time: predicted loss minus detection (s), bins of " + width + " s",
    yLabel: String, yTitle: "alerts"});
  p.ctx.fillStyle = "#7a8fb0";
  counts.forEach((n, i) => {
    const x0 = p.px(first + i * width), x1 = p.px(first + (i + 1) * width);
    p.ctx.fillRect(x0 + 1, p.py(n), x1 - x0 - 2, p.py(0) - p.py(n));
  });
  p.done();
}

// The indices [i0, i1) of track k's points in alert a's view.
function viewSpan(k, a) {
  const t = report.tracks[k].t;
  return [firstAtOrAfter(t, a.from), firstAtOrAfter(t, a.to + 1e-6)];
}

// The positions of alert a's pair at t_s (null for an aircraft unknown then).
function pairAt(a, t_s) {
  return [a.a, a.b].map(k => (k === null ? null : positionAt(k, t_s)));
}

function drawMap(canvas) {
  const tracks = report.tracks.filter(t => t.t.length);
  if (!tracks.length) return noData(canvas);
  let lat = 0, n = 0, box = [Infinity, -Infinity, Infinity, -Infinity];
  for (const t of tracks) for (const v of t.lat) { lat += v; ++n; }
  const lon0 = tracks[0].lon[0], xy = projection(lat / n, lon0);
  for (const t of tracks) t.lat.forEach((v, i) => {
    const q = xy({lat: v, lon: t.lon[i]});
    box = [Math.min(box[0], q.x), Math.max(box[1], q.x),
           Math.min(box[2], q.y), Math.max(box[3], q.y)];
  });
  const p = plot(canvas, [box[0], box[1]], [box[2], box[3]], {
    equal: true, xLabel: v => v.toFixed(0), xTitle: "east (km)", yLabel: v => v.toFixed(0),
    yTitle: "north (km)"});
  const screen = q => { const s = xy(q); return {x: p.px(s.x), y: p.py(s.y)}; };
  p.ctx.strokeStyle = "rgba(120, 120, 120, 0.35)";
  p.ctx.lineWidth = 0.6;
  report.tracks.forEach((t, k) => strokeTrack(p.ctx, k, 0, t.t.length, report.map_stride, screen));
  p.ctx.lineWidth = 1;
  // The nuisances first, so that the rarer outcomes stay visible on top of them.
  for (const outcome of ["nuisance", "relevant", "valid", "hit"])
    for (const a of report.alerts.filter(a => a.outcome === outcome))
      for (const q of pairAt(a, a.detected))
        if (q) {
          const s = screen(q);
          dot(p.ctx, s.x, s.y, 3, report.outcome_colours[outcome], true);
        }
  p.done();
}

// Alert a's pair seen from above, from a.from to a.to.
function drawPlan(canvas, a) {
  const ks = [a.a, a.b], spans = ks.map(k => (k === null ? null : viewSpan(k, a)));
  const points = [];
  ks.forEach((k, j) => {
    if (k === null) return;
    const tr = report.tracks[k];
    for (let i = spans[j][0]; i < spans[j][1]; ++i) points.push({lat: tr.lat[i], lon: tr.lon[i]});
  });
  if (!points.length) return noData(canvas);
  const xy = projection(points.reduce((s, q) => s + q.lat, 0) / points.length, points[0].lon);
  const xs = extent(points.map(q => xy(q).x)), ys = extent(points.map(q => xy(q).y));
  const pad = report.horizontal_m / 1000;  // the minimum's ring fits around a track at the edge
  const p = plot(canvas, [xs[0] - pad, xs[1] + pad], [ys[0] - pad, ys[1] + pad],
                 {equal: true, xLabel: v => v.toFixed(0), xTitle: "east (km)",
                  yLabel: v => v.toFixed(0), yTitle: "north (km)"});
  const screen = q => { const s = xy(q); return {x: p.px(s.x), y: p.py(s.y)}; };
  const kmPixels = p.px(1) - p.px(0);
  const ctx = p.ctx;
  if (a.plan) {
    const [qa, qb] = pairAt(a, a.plan.t);
    if (qa && qb) {
      const sa = screen(qa), sb = screen(qb);
      ctx.setLineDash([4, 4]);
      dot(ctx, sa.x, sa.y, kmPixels * report.horizontal_m / 1000, "#bbb", false);
      ctx.beginPath();
      ctx.moveTo(sa.x, sa.y);
      ctx.lineTo(sb.x, sb.y);
      ctx.strokeStyle = "#2e7d32";
      ctx.stroke();
      ctx.setLineDash([]);
      dot(ctx, sa.x, sa.y, 6, "#2e7d32", false);
      dot(ctx, sb.x, sb.y, 6, "#2e7d32", false);
    }
  }
  ks.forEach((k, j) => {
    if (k === null) return;
    ctx.strokeStyle = PAIR_COLOURS[j];
    ctx.lineWidth = 1.5;
    strokeTrack(ctx, k, spans[j][0], spans[j][1], 1, screen);
    ctx.lineWidth = 1;
    const drawn = [];
    for (let i = spans[j][0]; i < spans[j][1]; ++i) {
      drawn.push(screen({lat: report.tracks[k].lat[i], lon: report.tracks[k].lon[i]}));
      dot(ctx, drawn.at(-1).x, drawn.at(-1).y, 1.5, PAIR_COLOURS[j], true);
    }
    if (drawn.length > 1) arrowHead(ctx, drawn.at(-2), drawn.at(-1), PAIR_COLOURS[j]);
    const q = positionAt(k, a.detected);
    if (!q) return;
    const s = screen(q);
    dot(ctx, s.x, s.y, 5, PAIR_COLOURS[j], true);
    ctx.fillStyle = PAIR_COLOURS[j];
    ctx.font = "12px sans-serif";
    ctx.fillText(report.tracks[k].id, s.x + 8, s.y - 6);
  });
  p.done();
}

// Alert a's pair's altitudes against time, flight levels on the left, metres on the right.
function drawVertical(canvas, a) {
  const alts = [];
  for (const k of [a.a, a.b].filter(k => k !== null)) {
    const [i0, i1] = viewSpan(k, a);
    alts.push(...report.tracks[k].alt.slice(i0, i1));
  }
  if (!alts.length) return noData(canvas);
  const [lowest, highest] = extent(alts);
  const lo = lowest - 1000 * FT, hi = highest + 1000 * FT;  // a level's room above and below
  const p = plot(canvas, [a.from, a.to], [lo / FT / 100, hi / FT / 100], {
    y2: [lo, hi], xTicks: timeTicks(a.from, a.to), xLabel: utc, xTitle: "UTC",
    yLabel: v => "FL" + String(Math.round(v)).padStart(3, "0"), yTitle: "flight level",
    y2Label: v => v.toFixed(0), y2Title: "m"});
  const ctx = p.ctx;
  let row = 0;  // each mark's label a line lower than the last, so that near marks stay legible
  const at = (t, label, colour, dash) => {
    ctx.setLineDash(dash);
    ctx.strokeStyle = colour;
    ctx.beginPath();
    ctx.moveTo(p.px(t), p.py(p.y[0]));
    ctx.lineTo(p.px(t), p.py(p.y[1]));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = colour;
    ctx.fillText(label, p.px(t) + 3, p.py(p.y[1]) + 12 * ++row);
  };
  at(a.detected, "detected", "#000", []);
  at(a.loss, "predicted loss", "#c62828", [6, 3]);
  if (a.end !== null) at(a.end, "ended", "#777", [2, 3]);
  if (a.plan) at(a.plan.t, "closest in plan", "#2e7d32", [4, 4]);
  [a.a, a.b].forEach((k, j) => {
    if (k === null) return;
    ctx.strokeStyle = PAIR_COLOURS[j];
    ctx.lineWidth = 1.5;
    strokeTrack(ctx, k, ...viewSpan(k, a), 1, q => ({x: p.px(q.t), y: p.py2(q.alt)}));
    ctx.lineWidth = 1;
  });
  for (const m of a.manoeuvres) {
    const j = m.track === a.track_a ? 0 : 1, k = [a.a, a.b][j];
    const q = k === null ? null : positionAt(k, m.begin);
    if (!q) continue;
    dot(ctx, p.px(m.begin), p.py2(q.alt), 4, PAIR_COLOURS[j], true);
    ctx.fillStyle = PAIR_COLOURS[j];
    ctx.fillText(m.kind, p.px(m.begin) + 6, p.py2(q.alt) + 14);
  }
  p.done();
}

function describe(a) {
  const change = m => m.kind === "level_change" ? height(m.change)
                    : m.kind === "turn" ? m.change.toFixed(0) + " degrees"
                    : (m.change / NM * 3600).toFixed(0) + " kt";
  const seen = a.manoeuvres.map(m => m.track + ": " + m.kind + " (" + change(m) + ") begun " +
                                     utc(m.begin) + ", seen " + utc(m.seen));
  const advice = a.advice === null ? ["none"] : [
    a.advice.text || a.advice.kind, a.advice.kind + " for " + a.advice.track,
    a.advice.verified ? "verified" : "not verified",
    a.advice.agrees === null ? "agreement unknown (no manoeuvre seen)"
                             : a.advice.agrees ? "agrees with the first manoeuvre seen"
                                               : "does not agree with the first manoeuvre seen"];
  return [
    ["Alert", [a.id + (a.raised > 1 ? " (raised " + a.raised + " times)" : "")]],
    ["Outcome", [a.outcome + (a.cause === null ? "" : " (" + a.cause + ")") +
                 (a.single_update ? ", single update" : "")]],
    ["Detected", [utc(a.detected) + " UTC"]],
    ["Predicted loss",
     [utc(a.loss) + " UTC, lead time " + (a.loss - a.detected).toFixed(0) + " s"]],
    ["Ended", [a.end === null ? "not before the recording stopped"
                              : utc(a.end) + " UTC, after " + (a.end - a.detected).toFixed(0) +
                                  " s"]],
    ["Closest approach over the flights", [
      "horizontal while vertically within: " +
          (a.closest_h === null ? "never" : distance(a.closest_h)),
      "vertical while horizontally within: " +
          (a.closest_v === null ? "never" : height(a.closest_v))]],
    ["Closest in plan in this view", [a.plan === null ? "no data" :
      utc(a.plan.t) + " UTC: " + distance(a.plan.h) + " apart, " + height(a.plan.v) +
          " vertically"]],
    ["Manoeuvres seen", seen.length ? seen : ["none"]],
    ["First advice", advice]];
}

function showAlert(i) {
  const a = report.alerts[i];
  document.querySelectorAll("#alert-table tr.chosen").forEach(r => r.classList.remove("chosen"));
  document.getElementById("alert-row-" + i).classList.add("chosen");
  drawPlan(document.getElementById("plan-view"), a);
  drawVertical(document.getElementById("vertical-view"), a);
  const dl = document.createElement("dl");
  for (const [term, lines] of describe(a)) {
    const dt = document.createElement("dt");
    dt.textContent = term;
    dl.append(dt);
    for (const line of lines) {
      const dd = document.createElement("dd");
      dd.textContent = line;
      dl.append(dd);
    }
  }
  document.getElementById("alert-detail").replaceChildren(dl);
}

function fillAlertTable() {
  const body = document.querySelector("#alert-table tbody");
  report.alerts.forEach((a, i) => {
    const row = body.insertRow();
    row.id = "alert-row-" + i;
    row.dataset.outcome = a.outcome;
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = report.outcome_colours[a.outcome];
    const cells = [String(i + 1), a.track_a + " – " + a.track_b, utc(a.detected),
      (a.loss - a.detected).toFixed(0), a.outcome + (a.cause === null ? "" : " (" + a.cause + ")"),
      a.closest_h === null ? "" : (a.closest_h / 1000).toFixed(1),
      a.closest_v === null ? "" : Math.round(a.closest_v / FT).toString(),
      a.manoeuvres.map(m => m.track + " " + m.kind).join(", "),
      a.advice === null ? "" : (a.advice.text || a.advice.kind) + (a.advice.verified ? " ✓" : "")
    ];
    cells.forEach((text, c) => {
      const cell = row.insertCell();
      if (c === 4) cell.append(swatch);
      cell.append(text);
    });
    row.addEventListener("click", () => showAlert(i));
  });
  if (!report.alerts.length) {
    const cell = body.insertRow().insertCell();
    cell.colSpan = 9;
    cell.textContent = "no data";
  }
  document.getElementById("outcome-filter").addEventListener("change", e => {
    for (const row of body.rows)
      row.hidden = e.target.value !== "all" && row.dataset.outcome !== e.target.value;
  });
}

drawHours(document.getElementById("hours-plot"));
drawLeadTimes(document.getElementById("lead-plot"));
drawMap(document.getElementById("map-plot"));
fillAlertTable();
if (report.alerts.length) showAlert(0);
else ["plan-view", "vertical-view"].forEach(id => noData(document.getElementById(id)));
document.body.dataset.rendered = "ok";
)js";

// A table of figures, a row each with its report.json key (figure-KEY), value and definition.
void write_figure_table(std::ostream& out, std::string_view id, const std::vector<Figure>& rows) {
  out << "<table id=\"" << id << "\">\n<tr><th>Figure</th><th>Value</th><th>Definition</th></tr>\n";
  for (const Figure& f : rows)
    out << "<tr id=\"figure-" << f.key << "\"><th>" << f.name << " <code>" << f.key
        << "</code></th><td class=\"value\">" << escaped(f.value) << "</td><td>"
        << escaped(f.definition) << "</td></tr>\n";
  out << "</table>\n";
}

// The time-shifted conflicts: their figures and one row per copy, as plain HTML.
void write_shifted(std::ostream& out, const ShadowReport& r, const ShiftedConflicts& shifted,
                   const ReportSettings& settings) {
  const auto at = [&](std::int64_t utc_ns) {
    return utc(r, static_cast<double>(utc_ns - r.epoch_ns) * 1e-9);
  };
  const std::string warning = fixed(settings.min_warning_s, 0) + " s";
  const std::string share = shifted.conflicts > 0
                                ? " (" +
                                      percent(static_cast<double>(shifted.detected) /
                                              static_cast<double>(shifted.conflicts)) +
                                      ")"
                                : "";
  const std::vector<Figure> rows{
      {"shifted_copies", "Copies", std::to_string(shifted.copies.size()),
       "copies of real flights planned, each shifted in time to meet another real flight (its "
       "met flight) at its level in a crossing, the target closest approach drawn uniformly in "
       "[0, 0.5 x the horizontal minimum)"},
      {"shifted_conflicts", "Conflicts", std::to_string(shifted.conflicts),
       "copies whose loss with their met flight happened in the recording"},
      {"shifted_detected", "Detected in time", std::to_string(shifted.detected) + share,
       "conflicts with an alert of the pair detected at least " + warning +
           " before the loss began"},
      {"shifted_missed", "Missed", std::to_string(shifted.missed),
       "conflicts not detected in time (late or never)"},
      {"shifted_no_loss", "No loss", std::to_string(shifted.no_loss),
       "copies whose loss the real tracks took away"},
      {"shifted_lead_time_s_p50", "Lead time, median", or_no_data(shifted.lead_time_s_p50, 1, " s"),
       "the loss's beginning minus the detection, over the conflicts alerted (nearest rank)"},
      {"shifted_other_alerts", "Other alerts", std::to_string(shifted.other_alerts),
       "alerts of a copy with any aircraft but its met flight"}};
  out << "<h2>Time-shifted conflicts</h2>\n<p>Made, not flown: they are left out of every "
         "figure above.</p>\n";
  write_figure_table(out, "shifted-figures", rows);
  out << "<div class=\"alert-list\">\n<table id=\"shifted-table\">\n<thead><tr>"
         "<th>Copy</th><th>Of</th><th>Met flight</th><th>Crossing (deg)</th>"
         "<th>Target CPA (km)</th><th>Loss began (UTC)</th><th>Closest (km)</th>"
         "<th>Detected (UTC)</th><th>Lead (s)</th><th>Outcome</th></tr></thead>\n<tbody>\n";
  for (const ShiftedConflict& c : shifted.copies) {
    const std::optional<double> lead = c.lead_s();
    out << "<tr><td>" << escaped(c.copy.copy_id) << "</td><td>" << escaped(c.copy.original_id)
        << "</td><td>" << escaped(c.copy.met_id) << "</td><td>" << fixed(c.copy.crossing_deg, 0)
        << "</td><td>" << fixed(c.copy.target_cpa_m / 1000.0, 1) << "</td><td>"
        << (c.loss ? utc(r, c.loss->begin_s) : at(c.copy.loss_time_ns) + " (planned)")
        << "</td><td>" << (c.closest_h_m ? fixed(*c.closest_h_m / 1000.0, 1) : "") << "</td><td>"
        << (c.detected_s ? utc(r, *c.detected_s) : "") << "</td><td>"
        << (lead ? fixed(*lead, 0) : "") << "</td><td>" << to_string(c.outcome) << "</td></tr>\n";
  }
  if (shifted.copies.empty()) out << "<tr><td colspan=\"10\">no data</td></tr>\n";
  out << "</tbody>\n</table>\n</div>\n";
}

}  // namespace

void write_report_html(std::ostream& out, const ShadowReport& report,
                       const RecordedTraffic& traffic, const ReportSettings& settings,
                       const ReportProvenance& provenance) {
  const simulator::SeparationMinima& minima = settings.minima;
  double last_s = 0.0;
  for (const FlownTrack& t : traffic.tracks)
    if (!t.samples.empty()) last_s = std::max(last_s, t.samples.back().t_s);
  // The Content-Security-Policy lets the page load nothing at all: a resource that a change
  // might add from the network is refused, and the browser test sees the refusal.
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\n"
         "<link rel=\"icon\" href=\"data:,\">\n<title>Shadow report: "
      << escaped(provenance.recording) << "</title>\n<style>" << kStyle << "</style>\n</head>\n"
      << "<body>\n<h1>Shadow report: the advisory service judged on recorded traffic</h1>\n"
      << "<table id=\"provenance\">\n<tr><th>Recording</th><td>" << escaped(provenance.recording)
      << "</td></tr>\n<tr><th>Traffic (UTC)</th><td>"
      << (report.track_samples > 0 ? utc(report, 0.0) + " to " + utc(report, last_s) : "no data")
      << "</td></tr>\n<tr><th>Model id</th><td>"
      << (report.model_id.empty() ? "no data" : escaped(report.model_id))
      << "</td></tr>\n<tr><th>Revision</th><td>" << escaped(provenance.revision)
      << "</td></tr>\n<tr><th>Evaluated in</th><td>" << fixed(provenance.wall_s, 1)
      << " s</td></tr>\n</table>\n";

  out << "<h2>Judged by</h2>\n<table id=\"settings\">\n<tr><th>Horizontal minimum</th><td>"
      << fixed(minima.horizontal_m, 0) << " m ("
      << fixed(simulator::m_to_nm(minima.horizontal_m), 2)
      << " NM)</td></tr>\n<tr><th>Vertical minimum</th><td>" << metres_and_feet(minima.vertical_m)
      << "</td></tr>\n<tr><th>Altimetry tolerance</th><td>"
      << metres_and_feet(minima.altimetry_tolerance_m)
      << "</td></tr>\n<tr><th>Vertical-rate dead band</th><td>"
      << fixed(settings.vertical_rate_dead_band_mps, 3) << " m/s ("
      << fixed(settings.vertical_rate_dead_band_mps / simulator::kFeetPerMinuteToMps, 0)
      << " ft/min)</td></tr>\n<tr><th>Warning due</th><td>" << fixed(settings.min_warning_s, 0)
      << " s before a loss</td></tr>\n<tr><th>Gaps not bridged</th><td>over "
      << fixed(settings.max_gap_s, 0) << " s</td></tr>\n</table>\n"
      << "<p>A pair is in loss at an instant when its horizontal distance (the chord between the "
         "ground points) is under the horizontal minimum and its vertical distance under the "
         "vertical minimum less half the two tracks' altitude quanta and the altimetry "
         "tolerance. Times are on the data clock.</p>\n";

  out << "<h2>Figures</h2>\n";
  write_figure_table(out, "figures", figures(report, settings));

  out << "<h2>Outcomes</h2>\n<table id=\"outcomes\">\n"
         "<tr><th>Outcome</th><th>Alerts</th><th>Share</th><th>Definition (the first that "
         "holds)</th></tr>\n";
  for (const OutcomeStyle& o : kOutcomes) {
    const std::uint64_t n = report.count(o.outcome);
    out << "<tr id=\"figure-alerts_" << to_string(o.outcome) << "\"><th>" << swatch(o.colour)
        << to_string(o.outcome) << " <code>alerts_" << to_string(o.outcome)
        << "</code></th><td class=\"value\">" << n << "</td><td>"
        << (report.alerts.empty()
                ? "no data"
                : percent(static_cast<double>(n) / static_cast<double>(report.alerts.size())))
        << "</td><td>" << escaped(outcome_definition(o.outcome)) << "</td></tr>\n";
  }
  out << "</table>\n";

  if (report.shifted) write_shifted(out, report, *report.shifted, settings);

  out << "<h2>Plots</h2>\n<div class=\"plots\">\n"
         "<figure><canvas id=\"hours-plot\" width=\"640\" height=\"300\"></canvas><figcaption>"
         "Alerts by the UTC hour of day of their detection (bars) against the flights seen in "
         "that hour (line).</figcaption></figure>\n"
         "<figure><canvas id=\"lead-plot\" width=\"640\" height=\"300\"></canvas><figcaption>"
         "Lead times of the alerts: predicted loss minus detection.</figcaption></figure>\n"
         "<figure><canvas id=\"map-plot\" width=\"1300\" height=\"800\"></canvas><figcaption>"
         "The tracks (grey, about one point per "
      << fixed(kViewStepS * kMapStride, 0)
      << " s) and the positions of each alert's pair at detection, by outcome:";
  for (const OutcomeStyle& o : kOutcomes) out << " " << swatch(o.colour) << to_string(o.outcome);
  out << ". Equirectangular, scaled by the cosine of the mean latitude.</figcaption></figure>\n"
         "</div>\n";

  out << "<h2>Alerts</h2>\n<p>Choose an alert in the table: its pair in plan and in vertical "
         "view from "
      << fixed(kViewMarginS, 0)
      << " s before detection to as long after the later of its end and its predicted loss "
         "(about one point per "
      << fixed(kViewStepS, 0)
      << " s), the positions at detection filled, the closest approach in plan ringed with the "
         "horizontal minimum around the first aircraft.</p>\n"
         "<div class=\"alerts\">\n<div>\n"
         "<canvas id=\"plan-view\" width=\"640\" height=\"560\"></canvas><br>\n"
         "<canvas id=\"vertical-view\" width=\"640\" height=\"320\"></canvas>\n"
         "<div id=\"alert-detail\"></div>\n</div>\n<div class=\"alert-list\">\n"
         "<label>Outcome <select id=\"outcome-filter\"><option value=\"all\">all</option>";
  for (const OutcomeStyle& o : kOutcomes) out << "<option>" << to_string(o.outcome) << "</option>";
  out << "</select></label>\n<table id=\"alert-table\">\n<thead><tr><th>#</th><th>Pair</th>"
         "<th>Detected (UTC)</th><th>Lead (s)</th><th>Outcome</th><th>Closest h (km)</th>"
         "<th>Closest v (ft)</th><th>Manoeuvres seen</th><th>First advice</th></tr></thead>\n"
         "<tbody></tbody>\n</table>\n</div>\n</div>\n";

  out << R"(<script type="application/json" id="report-data">)"
      << script_json(page_data(report, traffic, settings)) << "</script>\n<script>" << kScript
      << "</script>\n</body>\n</html>\n";
}

}  // namespace atc::shadow
