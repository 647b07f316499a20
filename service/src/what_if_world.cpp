// The pictures advice is computed and verified on: the pair, its partners and neighbours, with
// the earlier conflicts' instructions flown.
#include "atc/service/what_if_world.hpp"

#include <algorithm>
#include <utility>

#include "atc/service/command_reach.hpp"

namespace atc::service {

using simulator::Trajectory;

policy::Observation WhatIfWorld::observation_of(const TrackState& track) const {
  const TrackSample& s = track.sample;
  // The type as reported (the track's, else its plan's): the encoder marks an unknown one.
  std::string type = s.aircraft_type;
  if (const icd::FlightPlan* plan = picture_.flight_plan_of(track); type.empty() && plan != nullptr)
    type = plan->aircraft_type;
  return {{s.lat_deg, s.lon_deg}, s.alt_m, s.gs_mps, s.track_deg, s.vs_mps, std::move(type)};
}

std::map<std::string, int> WhatIfWorld::conflict_partners(const TrackedConflict& c) const {
  std::map<std::string, int> partners;
  for (const auto& [id, other] : book_.conflicts()) {
    if (id == c.detected.id || other.state != ConflictState::kPredicted) continue;
    for (const auto& [member, bit] : {std::pair{&c.detected.a, 1}, std::pair{&c.detected.b, 2}}) {
      if (other.detected.a == *member) partners[other.detected.b] |= bit;
      if (other.detected.b == *member) partners[other.detected.a] |= bit;
    }
  }
  return partners;
}

double WhatIfWorld::later_windows_end(const TrackedConflict& c,
                                      const std::map<std::string, int>& partners) const {
  const auto instructable = [&c, &partners](const std::string& id) {
    return id == c.detected.a || id == c.detected.b || partners.count(id) != 0;
  };
  double end_s = 0.0;
  for (const auto& [id, k] : book_.conflicts()) {
    if (k.state != ConflictState::kPredicted ||
        !loss_before(c.detected.loss.los_t_s, c.detected.id, k.detected.loss.los_t_s, id))
      continue;
    if (instructable(k.detected.a) || instructable(k.detected.b))
      end_s = std::max(end_s, k.detected.loss.los_t_s + ConflictBook::kEndAfterCpaS);
  }
  return end_s;
}

std::array<const Trajectory*, 3> InstructedFlights::flights_of(const std::string& id,
                                                               const Trajectory* prediction) const {
  const auto now = substitute.find(id);
  if (now == substitute.end() || now->second == nullptr) return {prediction, nullptr, nullptr};
  const auto later = late.find(id);
  return {now->second, later != late.end() ? later->second : nullptr,
          answered.count(id) != 0 ? nullptr : prediction};
}

const Trajectory* WhatIfWorld::flown_with_instruction(const std::string& id,
                                                      InstructedFlights& flown) {
  const auto known = flown.substitute.find(id);
  if (known != flown.substitute.end()) return known->second;
  const Trajectory* out = nullptr;
  const auto instruction = flown.instructed.find(id);
  const TrackState* track = instruction == flown.instructed.end() ? nullptr : picture_.find(id);
  if (std::optional<simulator::TrafficAircraft> a =
          track == nullptr ? std::nullopt : intents_.flown_aircraft_of(*track)) {
    const double t_s = clock_.seconds_of(track->sample.time_ns);
    const simulator::PredictionSettings settings = settings_.prediction();
    if (std::optional<Trajectory> late = predictor_.what_if_at(
            *a, instruction->second, t_s, clock_.now_s(picture_) + settings_.advice.act_delay_s,
            settings, nullptr, settings_.advice.band)) {
      flown.trajectories.push_back(std::move(*late));
      flown.late[id] = &flown.trajectories.back();
    }
    const simulator::CommandOutcome o = simulator::apply_command(
        instruction->second, a->intent, a->state, *a->perf, settings_.advice.band);
    if (o.accepted()) {
      a->intent = *o.intent;
      if (std::optional<Trajectory> t = predictor_.predict(*a, t_s, settings)) {
        flown.trajectories.push_back(std::move(*t));
        flown.aircraft[id] = *a;
        out = &flown.trajectories.back();
      }
    }
  }
  flown.substitute[id] = out;
  return out;
}

std::optional<ConflictPicture> WhatIfWorld::picture_of(const TrackedConflict& c, double t_now_s,
                                                       InstructedFlights& flown) {
  ConflictPicture p;
  p.t_s = t_now_s;
  p.t_los_s = c.detected.loss.los_t_s;
  p.window_end_s = p.t_los_s + ConflictBook::kEndAfterCpaS;
  // A resume is verified over the whole detection horizon: once flown, it must not lead back
  // into a conflict the service would detect (and advise again at once).
  if (c.resume_due)
    p.window_end_s = std::max(p.window_end_s, t_now_s + settings_.monitor.detect_horizon_s);
  // An aircraft an earlier conflict's first-ranked resolution instructs flies that resolution
  // here, as a pair member or as a neighbour; it is flown with it only when this conflict's
  // check meets it (there may be many earlier advisories far away).
  const EarlierInstructions earlier = ledger_.instructions_before(c, book_, intents_);
  flown.instructed = earlier.by_track;
  for (const auto& [id, k] : book_.conflicts()) {
    if (!loss_before(k.detected.loss.los_t_s, id, c.detected.loss.los_t_s, c.detected.id)) continue;
    for (const auto& [x, y] :
         {std::pair{&k.detected.a, &k.detected.b}, {&k.detected.b, &k.detected.a}})
      if ((*y == c.detected.a || *y == c.detected.b) && flown.instructed.count(*x) != 0)
        flown.answered.insert(*x);
  }
  const std::map<std::string, int> partners = conflict_partners(c);
  p.cluster = std::any_of(partners.begin(), partners.end(),
                          [](const auto& partner) { return partner.second == 3; });
  // The later conflicts of the aircraft this advice may instruct are checked with it as flown:
  // it is verified through their windows too (within the detection horizon), or one of them
  // meets a loss it leads into just past this window, and nothing verifies for it.
  p.window_end_s = std::max(p.window_end_s, std::min(later_windows_end(c, partners),
                                                     t_now_s + settings_.monitor.detect_horizon_s));

  const std::array<std::string, 2> ids{c.detected.a, c.detected.b};
  for (std::size_t m = 0; m < 2; ++m) {
    const TrackState* track = picture_.find(ids.at(m));
    const Trajectory* prediction = monitor_.prediction_of(ids.at(m));
    if (track == nullptr || prediction == nullptr) return std::nullopt;
    bool assumed = false;
    std::optional<simulator::TrafficAircraft> a = intents_.flown_aircraft_of(*track, &assumed);
    if (!a) return std::nullopt;  // its clearance cannot be flown on its plan
    const Trajectory* own = flown_with_instruction(ids.at(m), flown);
    p.pair.at(m) = PairAircraft{ids.at(m),
                                track->sample.callsign,
                                own != nullptr ? flown.aircraft[ids.at(m)] : *a,
                                clock_.seconds_of(track->sample.time_ns),
                                own != nullptr ? own : prediction,
                                own != nullptr,
                                assumed};
    p.observations.push_back(observation_of(*track));
    if (const auto planned = earlier.planned.find(ids.at(m)); planned != earlier.planned.end())
      p.planned =
          PlannedCommand{m == 0 ? policy::PairMember::kA : policy::PairMember::kB, planned->second};
  }
  // This conflict's own first resolution, a command for each aircraft of the pair: once the
  // first is cleared, the other is advised (and checked again first).
  if (const auto own = ledger_.published.find(c.detected.id);
      !p.planned && own != ledger_.published.end() && !own->second.ranked.empty()) {
    const PublishedResolution& first = own->second.ranked.front();
    const std::optional<PartnerCommand>& with = first.resolution.with;
    if (first.resolution.verified && with &&
        intents_.in_force(first.callsign, first.resolution.command, first.resolution.target) &&
        !intents_.in_force(with->callsign, with->command, with->target))
      for (std::size_t m = 0; m < 2; ++m)
        if (ids.at(m) == with->track_id)
          p.planned = PlannedCommand{m == 0 ? policy::PairMember::kA : policy::PairMember::kB,
                                     with->command};
  }
  const std::vector<std::string> pair{ids[0], ids[1]};
  const double window_end_s = p.window_end_s;
  // What verifies keeps the buffer beyond the minima: the neighbours are those within it too.
  const double buffer_h_m =
      settings_.advice.minima.horizontal_m - settings_.monitor.minima.horizontal_m;
  // The aircraft a flight of the pair meets, each as flown: those near it by their predictions,
  // and the instructed ones whose instruction may bring them near (within its reach: a resume
  // back to the level another resumes to, 600 m from either's prediction, went unseen).
  const auto meets = [this, &flown, pair, t_now_s, window_end_s,
                      buffer_h_m](const Trajectory& subject) {
    const simulator::SeparationMinima& minima = settings_.advice.minima;
    std::vector<const Trajectory*> out;
    const auto add = [&](const Trajectory* t) {
      flown_with_instruction(t->id, flown);
      for (const Trajectory* as_flown : flown.flights_of(t->id, t))
        if (as_flown != nullptr && std::find(out.begin(), out.end(), as_flown) == out.end())
          out.push_back(as_flown);
    };
    for (const Trajectory* t : monitor_.near(subject, t_now_s, window_end_s, pair, buffer_h_m))
      add(t);
    if (!flown.instructed.empty())
      for (const Trajectory* t :
           monitor_.near(subject, t_now_s, window_end_s, pair, kSearchReachH_m, kSearchReachV_m)) {
        const auto instruction = flown.instructed.find(t->id);
        if (instruction == flown.instructed.end()) continue;
        const Reach r = reach_of(instruction->second);
        if (simulator::any_loss(subject, *t, t_now_s, window_end_s,
                                {minima.horizontal_m + r.h_m, minima.vertical_m + r.v_m}))
          add(t);
      }
    return out;
  };
  std::vector<const Trajectory*> near;
  for (std::size_t m = 0; m < 2; ++m)
    for (const Trajectory* t : meets(*p.pair.at(m).prediction))
      if (std::find(near.begin(), near.end(), t) == near.end()) near.push_back(t);
  for (const Trajectory* t : near) {
    p.neighbours.push_back(t);
    if (const TrackState* n = picture_.find(t->id)) p.observations.push_back(observation_of(*n));
  }
  // The partners free to take a command with a pair aircraft's: not instructed, as predicted
  // (the neighbours hold the same predictions).
  for (const auto& partner : partners) {
    const std::string& id = partner.first;
    const TrackState* track = picture_.find(id);
    const Trajectory* prediction = monitor_.prediction_of(id);
    if (track == nullptr || prediction == nullptr || flown.instructed.count(id) != 0) continue;
    bool assumed = false;
    if (std::optional<simulator::TrafficAircraft> a = intents_.flown_aircraft_of(*track, &assumed))
      p.partners.push_back(PairAircraft{id, track->sample.callsign, std::move(*a),
                                        clock_.seconds_of(track->sample.time_ns), prediction, false,
                                        assumed});
  }
  p.neighbours_of = meets;
  return p;
}

}  // namespace atc::service
