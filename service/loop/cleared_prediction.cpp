// The service's prediction of a cleared aircraft, flown as the service flies it, against truth.
#include "cleared_prediction.hpp"

#include <algorithm>
#include <cmath>

#include "atc/common/quantile.hpp"
#include "atc/service/track_prediction.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/performance.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service::loop {

namespace {

constexpr double kDtS = 5.0;

// The position and altitude along `samples` (t_s strictly increasing) at t_s, linear between
// two; nullopt outside them.
template <class Sample>
std::optional<std::pair<simulator::LatLon, double>> at(const std::vector<Sample>& samples,
                                                       double t_s) {
  const auto after = std::lower_bound(samples.begin(), samples.end(), t_s,
                                      [](const Sample& s, double t) { return s.t_s < t; });
  if (after == samples.end()) return std::nullopt;
  if (after->t_s == t_s || after == samples.begin()) {
    if (after->t_s != t_s) return std::nullopt;
    return std::make_pair(after->position, after->alt_m);
  }
  const Sample& b = *after;
  const Sample& a = *(after - 1);
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  return std::make_pair(
      simulator::LatLon{a.position.lat_deg + w * (b.position.lat_deg - a.position.lat_deg),
                        a.position.lon_deg + w * (b.position.lon_deg - a.position.lon_deg)},
      a.alt_m + w * (b.alt_m - a.alt_m));
}

double seconds(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-9;
}

}  // namespace

std::vector<PredictionError> prediction_errors(const ClearedAircraft& cleared,
                                               const FlownTrack& truth, std::int64_t start_ns,
                                               std::string* refusal) {
  const simulator::PerformanceTable& table = simulator::PerformanceTable::builtin();
  const simulator::AircraftPerformance* type = table.find(cleared.sample.aircraft_type);
  if (type == nullptr) type = table.find(cleared.plan.aircraft_type);
  if (type == nullptr) type = &table.fallback();
  // On the scenario's clock, from the sample's time, as far as the last horizon.
  const double t0_s = seconds(start_ns, cleared.sample.time_ns);
  const double last_s = cleared.clearance.issued_t_s + kPredictionHorizonsS[2];
  simulator::TrajectoryPredictor predictor;
  const std::optional<simulator::Trajectory> p = cleared_flight(
      predictor, cleared.sample, cleared.plan, cleared.clearance, *type, cleared.filed_alt_m, t0_s,
      cleared.clearance.issued_t_s + cleared.pilot_reaction_s, {last_s - t0_s + kDtS, kDtS, false},
      {}, refusal);
  if (!p) return {};
  std::vector<simulator::TrajectorySample> predicted = p->samples;
  for (std::size_t k = 0; k < predicted.size(); ++k)
    predicted[k].t_s = p->t0_s + p->dt_s * static_cast<double>(k);
  std::vector<PredictionError> out;
  for (const double h : kPredictionHorizonsS) {
    const double t = cleared.clearance.issued_t_s + h;
    if (cleared.superseded_s && t > *cleared.superseded_s) continue;
    const auto want = at(predicted, t);
    const auto flew = at(truth.samples, t);
    if (!want || !flew) continue;
    out.push_back({cleared.clearance.callsign, cleared.clearance.kind, cleared.clearance.issued_t_s,
                   h, simulator::distance_m(want->first, flew->first),
                   want->second - flew->second});
  }
  return out;
}

nlohmann::ordered_json summarize_errors(const std::vector<PredictionError>& errors) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const double h : kPredictionHorizonsS) {
    std::vector<double> hs, vs;
    for (const PredictionError& e : errors) {
      if (e.horizon_s != h) continue;
      hs.push_back(e.h_m);
      vs.push_back(std::abs(e.v_m));
    }
    nlohmann::ordered_json j;
    j["n"] = hs.size();
    if (!hs.empty()) {
      j["h_p50_m"] = *common::nearest_rank(hs, 0.5);
      j["h_p95_m"] = *common::nearest_rank(hs, 0.95);
      j["h_max_m"] = *common::nearest_rank(hs, 1.0);
      j["v_p50_m"] = *common::nearest_rank(vs, 0.5);
      j["v_p95_m"] = *common::nearest_rank(vs, 0.95);
      j["v_max_m"] = *common::nearest_rank(vs, 1.0);
    }
    out[std::to_string(static_cast<int>(h))] = j;
  }
  return out;
}

}  // namespace atc::service::loop
