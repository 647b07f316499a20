// The relative encoder: each pair aircraft's own features and its neighbours in its track frame.
#include "atc/policy/relative_encoder.hpp"

#include <algorithm>
#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::policy {
namespace {

float bounded(double v, double lo, double hi) { return static_cast<float>(std::clamp(v, lo, hi)); }

/// A horizontal vector in the reference's frame: x along its track, y to its right.
struct Along {
  double x = 0.0, y = 0.0;
};

Along velocity(const Observation& o, double reference_track_deg) {
  const double relative = simulator::deg_to_rad(o.track_deg - reference_track_deg);
  return {o.gs_mps * std::cos(relative), o.gs_mps * std::sin(relative)};
}

}  // namespace

ReferenceIntent intent_of(const simulator::TrafficAircraft& aircraft) {
  const simulator::FlightIntent& intent = aircraft.intent;
  ReferenceIntent out;
  out.cleared_alt_m = intent.cleared_alt_m;
  if (intent.active_waypoint >= intent.route.size()) return out;
  const simulator::LatLon to = intent.route[intent.active_waypoint].position;
  out.to_waypoint_m = simulator::distance_m(aircraft.state.position, to);
  if (intent.active_waypoint + 1 < intent.route.size()) {
    const double next_leg_deg =
        simulator::bearing_deg(to, intent.route[intent.active_waypoint + 1].position);
    const double inbound_deg = simulator::bearing_deg(aircraft.state.position, to);
    out.turn_deg = simulator::rad_to_deg(
        simulator::wrap_pi(simulator::deg_to_rad(next_leg_deg - inbound_deg)));
  }
  return out;
}

std::size_t RelativeView::count() const {
  return elements.size() / RelativeEncoder::kElementFeatures;
}

RelativeEncoder::RelativeEncoder(const simulator::PerformanceTable& types) : types_(&types) {}

RelativeState RelativeEncoder::encode(std::span<const Observation> traffic,
                                      const std::array<ReferenceIntent, 2>& intents) const {
  RelativeState out;
  for (std::size_t r = 0; r < 2; ++r) encode_view(traffic, r, intents[r], out.views[r]);
  return out;
}

void RelativeEncoder::encode_view(std::span<const Observation> traffic, std::size_t reference,
                                  const ReferenceIntent& intent, RelativeView& view) const {
  const Observation& ref = traffic[reference];
  const double turn_rad = simulator::deg_to_rad(intent.turn_deg);
  const double type_scale = 1.0 / static_cast<double>(types_->types().size() + 1);
  view.own = {bounded((ref.alt_m - 9000.0) / 3000.0, -10.0, 10.0),
              bounded((ref.gs_mps - 210.0) / 110.0, -10.0, 10.0),
              bounded(ref.vs_mps / 20.0, -1.0, 1.0),
              bounded((intent.cleared_alt_m - ref.alt_m) / 1500.0, -2.0, 2.0),
              bounded(intent.to_waypoint_m / 100000.0, 0.0, 2.0),
              static_cast<float>(std::sin(turn_rad)),
              static_cast<float>(std::cos(turn_rad)),
              static_cast<float>(static_cast<double>(types_->index_of(ref.type) + 1) * type_scale)};

  const simulator::LocalFrame frame(ref.position);
  const double track_rad = simulator::deg_to_rad(ref.track_deg);
  const double s = std::sin(track_rad), c = std::cos(track_rad);
  const Along own_velocity = velocity(ref, ref.track_deg);
  const std::size_t partner = 1 - reference;
  view.elements.clear();
  const auto add = [&](std::size_t i) {
    const Observation& o = traffic[i];
    const simulator::Enu e = frame.to_enu(o.position, 0.0);
    const Along p{e[0] * s + e[1] * c, e[0] * c - e[1] * s};
    const double dz = o.alt_m - ref.alt_m;
    if (i != partner && (std::hypot(p.x, p.y) > kRange_m || std::abs(dz) > kLevelRange_m)) return;
    const Along v_other = velocity(o, ref.track_deg);
    const Along v{v_other.x - own_velocity.x, v_other.y - own_velocity.y};
    const double dvz = o.vs_mps - ref.vs_mps;
    const double speed2 = v.x * v.x + v.y * v.y;
    const double t_cpa =
        speed2 > 1e-9 ? std::clamp(-(p.x * v.x + p.y * v.y) / speed2, 0.0, kHorizon_s) : 0.0;
    const double relative_track = simulator::deg_to_rad(o.track_deg - ref.track_deg);
    const float features[kElementFeatures] = {
        i == partner ? 1.0F : 0.0F,
        bounded(dz / 600.0, -5.0, 5.0),
        static_cast<float>(p.x / 50000.0),
        static_cast<float>(p.y / 50000.0),
        static_cast<float>(v.x / 250.0),
        static_cast<float>(v.y / 250.0),
        bounded(dvz / 20.0, -2.0, 2.0),
        static_cast<float>(std::sin(relative_track)),
        static_cast<float>(std::cos(relative_track)),
        static_cast<float>(t_cpa / kHorizon_s),
        bounded(std::hypot(p.x + v.x * t_cpa, p.y + v.y * t_cpa) / 50000.0, 0.0, 4.0),
        bounded((dz + dvz * t_cpa) / 600.0, -5.0, 5.0),
        bounded(std::hypot(p.x, p.y) / 50000.0, 0.0, 4.0)};
    view.elements.insert(view.elements.end(), std::begin(features), std::end(features));
  };
  add(partner);
  for (std::size_t i = 2; i < traffic.size(); ++i) add(i);
}

}  // namespace atc::policy
