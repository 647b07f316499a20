// The advisory service's logic: picture, predictions, detection, the conflicts' life, advice.
#include "atc/service/advisory_engine.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "atc/common/log.hpp"
#include "atc/service/advisory_stability.hpp"
#include "atc/service/same_instruction.hpp"
#include "atc/service/track_prediction.hpp"

namespace atc::service {

using simulator::Trajectory;

namespace {

// The same command: kind, and change within 1 mm or 1 mm/s.
bool same_command(const simulator::AtcCommand& a, const simulator::AtcCommand& b) {
  return a.kind == b.kind && std::abs(a.change - b.change) < 1e-3;
}

// DESIGN's order of losses, made total: losses at one time (three converging on one point) in
// the order of their conflict ids, so that one of them comes first.
bool loss_before(double x_los_s, const std::string& x_id, double y_los_s, const std::string& y_id) {
  return x_los_s < y_los_s || (x_los_s == y_los_s && x_id < y_id);
}

// An advisory's first resolution if it is verified, else null.
const PublishedResolution* verified_first(const AdvisoryUpdate& a) {
  return !a.ranked.empty() && a.ranked.front().resolution.verified ? &a.ranked.front() : nullptr;
}

}  // namespace

EngineSettings EngineSettings::from(const AdvisorConfig& c) {
  EngineSettings s;
  s.picture.max_ahead_s = c.max_ahead_s;
  s.picture.max_wall_ahead_s = c.max_wall_ahead_s;
  s.picture.track_timeout_s = c.track_timeout_s;
  s.monitor.detect_horizon_s = c.detect_horizon_s;
  s.monitor.minima = {c.separation_h_m, c.separation_v_m};
  s.advice.k = static_cast<std::size_t>(c.k);
  s.advice.top_verified = static_cast<std::size_t>(c.top_verified);
  s.advice.urgent_below_s = c.urgent_below_s;
  s.advice.search_checks_per_s = c.search_checks_per_s;
  s.advice.act_delay_s = c.act_delay_s;
  s.advice.level_system = c.level_system;
  s.advice.minima = {c.separation_h_m + c.separation_buffer_h_m, c.separation_v_m};
  s.advice.detection_minima = s.monitor.minima;
  s.predict_horizon_s = c.predict_horizon_s;
  s.advise_before_s = c.advise_before_s;
  s.settle_s = c.settle_s;
  s.end_hold_s = c.end_hold_s;
  s.pilot_reaction_s = c.pilot_reaction_s;
  s.reask_interval_s = c.reask_interval_s;
  s.conformance_h_m = c.conformance_h_m;
  s.conformance_v_m = c.conformance_v_m;
  s.input_timeout_s = c.input_timeout_s;
  s.hysteresis_q = c.hysteresis_q;
  return s;
}

AdvisoryEngine::AdvisoryEngine(EngineSettings settings, const policy::Policy* policy)
    : settings_(settings),
      policy_(policy),
      picture_(settings.picture),
      monitor_(settings.monitor),
      book_(settings.end_hold_s),
      advisor_(policy, settings.advice),
      searches_(policy, settings.advice, settings.search_on_thread) {}

double AdvisoryEngine::clock_s(std::int64_t time_ns) {
  if (!epoch_ns_) {
    const auto step_ns = static_cast<std::int64_t>(std::llround(settings_.dt_s * 1e9));
    epoch_ns_ = time_ns - ((time_ns % step_ns) + step_ns) % step_ns;
  }
  return seconds_since(*epoch_ns_, time_ns);
}

double AdvisoryEngine::now_s() const {
  const std::optional<std::int64_t> t = picture_.data_time_ns();
  return t && epoch_ns_ ? seconds_since(*epoch_ns_, *t) : 0.0;
}

std::optional<double> AdvisoryEngine::filed_alt_of(const std::string& callsign) const {
  const auto known = filed_alt_m_.find(callsign);
  return known != filed_alt_m_.end() ? std::optional<double>(known->second.alt_m) : std::nullopt;
}

std::optional<simulator::TrafficAircraft> AdvisoryEngine::aircraft_of(const TrackState& track) {
  const icd::FlightPlan* plan = picture_.flight_plan_of(track);
  if (plan == nullptr) return std::nullopt;
  const auto c = clearances_.find(track.sample.callsign);
  const ClearanceInForce* clearance = c != clearances_.end() ? &c->second : nullptr;
  const std::optional<double> filed = filed_alt_of(track.sample.callsign);
  const bool held =
      clearance != nullptr && plan_holds(*plan, clock_s(plan->time_ns), *clearance, filed);
  return intent_aircraft(track.sample, *plan, clearance, held,
                         picture_.performance_of(track).performance, nullptr, filed);
}

std::optional<Trajectory> AdvisoryEngine::flight_before_reaction(
    const TrackState& track, double t_s, const simulator::PredictionSettings& settings) {
  const icd::FlightPlan* plan = picture_.flight_plan_of(track);
  const auto c = clearances_.find(track.sample.callsign);
  if (plan == nullptr || c == clearances_.end()) return std::nullopt;
  const ClearanceInForce& clearance = c->second;
  const double act_s = clearance.issued_t_s + settings_.pilot_reaction_s;
  const std::optional<double> filed = filed_alt_of(track.sample.callsign);
  if (t_s >= act_s || plan_holds(*plan, clock_s(plan->time_ns), clearance, filed))
    return std::nullopt;
  return cleared_flight(predictor_, track.sample, *plan, clearance,
                        picture_.performance_of(track).performance, filed, t_s, act_s, settings,
                        settings_.advice.band);
}

EngineOutput AdvisoryEngine::on_track(const TrackSample& sample, std::int64_t wall_now_ns) {
  EngineOutput out;
  const OfferResult offered = picture_.offer(sample, wall_now_ns);
  wall_now_ns_ = std::max(wall_now_ns_, wall_now_ns);
  if (!offered.is_accepted()) return out;
  last_accepted_wall_ns_ = wall_now_ns;
  newest_accepted_ns_ = std::max(newest_accepted_ns_, sample.time_ns);
  timed_out_ = false;
  const TrackState& track = offered.track();
  predict(track, out);

  // The conflicts of this aircraft that have come within the advice horizon, or are due to be
  // asked again.
  const double t_now = now_s();
  std::vector<TrackedConflict> due;
  for (const auto& [id, c] : book_.conflicts()) {
    if (c.detected.a != sample.track_id && c.detected.b != sample.track_id) continue;
    const auto asked = asked_t_s_.find(id);
    const double since_s = asked == asked_t_s_.end() ? 1e300 : t_now - asked->second;
    if (c.resume_due) {
      // A resume not verified yet (the pair too close still) is checked again each grid step.
      const auto published = published_.find(id);
      const bool verified = published != published_.end() && !published->second.ranked.empty() &&
                            published->second.ranked.front().resolution.verified;
      if (!verified && since_s >= settings_.dt_s) due.push_back(c);
      continue;
    }
    if (!advisable(c, t_now) || since_s < settings_.reask_interval_s) continue;
    due.push_back(c);
  }
  // In the order of the losses (DESIGN): the conflicts near them (of the same aircraft, or of
  // aircraft within a command's reach) with an earlier loss that have not been advised yet go
  // first, so that their instructions are in place (a later one advised first was advised again
  // when they came, and its first resolution replaced).
  std::set<std::string> aircraft;
  for (const TrackedConflict& c : due) aircraft.insert({c.detected.a, c.detected.b});
  bool near_found = false;  // the aircraft near them, looked up once one is needed
  std::vector<TrackedConflict> unasked;
  for (const auto& [id, c] : book_.conflicts()) {
    const std::string& conflict_id = id;
    if (due.empty() || asked_t_s_.count(id) != 0 || c.resume_due || !advisable(c, t_now) ||
        std::any_of(due.begin(), due.end(), [&conflict_id](const TrackedConflict& d) {
          return d.detected.id == conflict_id;
        }))
      continue;
    if (!near_found && aircraft.count(c.detected.a) == 0 && aircraft.count(c.detected.b) == 0) {
      aircraft = involved_with(aircraft);
      near_found = true;
    }
    if (aircraft.count(c.detected.a) != 0 || aircraft.count(c.detected.b) != 0)
      unasked.push_back(c);
  }
  due.insert(due.end(), unasked.begin(), unasked.end());
  std::sort(due.begin(), due.end(), [](const TrackedConflict& x, const TrackedConflict& y) {
    return loss_before(x.detected.loss.los_t_s, x.detected.id, y.detected.loss.los_t_s,
                       y.detected.id);
  });
  for (const TrackedConflict& c : due) {
    // Advising one may have advised, changed or ended another of the list.
    const auto now = book_.conflicts().find(c.detected.id);
    if (now == book_.conflicts().end()) continue;
    const auto asked = asked_t_s_.find(c.detected.id);
    if (asked != asked_t_s_.end() && asked->second == t_now) continue;
    advise(now->second, t_now, &sample, out);
  }
  return out;
}

bool AdvisoryEngine::advisable(const TrackedConflict& c, double t_now_s) const {
  return c.state == ConflictState::kPredicted && !c.not_predicted_since_s && settled(c) &&
         c.detected.loss.los_t_s - t_now_s <= settings_.advise_before_s;
}

void AdvisoryEngine::predict(const TrackState& track, EngineOutput& out) {
  const std::string& id = track.sample.track_id;
  const double t = clock_s(track.sample.time_ns);
  const Trajectory* current = monitor_.prediction_of(id);
  double& made_t_s = prediction_made_t_s_[id];
  const bool intent_changed = intent_changed_.erase(track.sample.callsign) > 0;
  if (current != nullptr && !intent_changed && t - made_t_s < settings_.max_prediction_age_s &&
      conforms(*current, track, t, settings_.conformance_h_m, settings_.conformance_v_m)) {
    ++counters_.conforming_samples;
    return;
  }
  DetectionMethod method = DetectionMethod::kIntent;
  const simulator::PredictionSettings horizon{settings_.predict_horizon_s, settings_.dt_s, true};
  // A clearance the pilot has not acted on yet is flown from the pilot's reaction on; one the
  // aircraft could not fly then (or any other) as aircraft_of applies it, at once.
  std::optional<Trajectory> prediction = flight_before_reaction(track, t, horizon);
  if (!prediction) {
    if (const std::optional<simulator::TrafficAircraft> a = aircraft_of(track)) {
      prediction = predictor_.predict(*a, t, horizon);
    } else {
      method = DetectionMethod::kState;
      prediction = straight_line(track, t, settings_.predict_horizon_s, settings_.dt_s);
    }
  }
  if (!prediction || prediction->samples.empty()) {
    ++counters_.unpredictable;
    return;
  }
  ++counters_.predictions;
  made_t_s = t;
  const std::vector<ConflictEvent> events = monitor_.update(id, std::move(*prediction), method, t);
  // A prediction renewed for a new intent (a plan, a clearance) ends what it clears at once;
  // one renewed for the track (its noise, its age) holds it (ConflictBook).
  apply(
      book_.on_detection(
          events, t, intent_changed ? ConflictBook::Ends::kAtOnce : ConflictBook::Ends::kAfterHold),
      out, &track.sample);
  // An aircraft new to the picture may stand in the way of advice verified without it.
  if (current == nullptr) reverify_near(id, t, &track.sample, out);
}

void AdvisoryEngine::reverify_near(const std::string& id, double t_now_s,
                                   const TrackSample* trigger, EngineOutput& out) {
  const Trajectory* prediction = monitor_.prediction_of(id);
  if (prediction == nullptr) return;
  std::set<std::string> near;
  for (const Trajectory* t :
       monitor_.near(*prediction, t_now_s, t_now_s + settings_.predict_horizon_s, {id},
                     kSearchReachH_m, kSearchReachV_m))
    near.insert(t->id);
  std::vector<TrackedConflict> again;
  for (const auto& [conflict_id, a] : published_) {
    if (a.ended || (near.count(a.track_a) == 0 && near.count(a.track_b) == 0)) continue;
    if (a.track_a == id || a.track_b == id) continue;  // advised with it already
    const auto c = book_.conflicts().find(conflict_id);
    if (c == book_.conflicts().end() || c->second.state != ConflictState::kPredicted ||
        c->second.resume_due)
      continue;
    again.push_back(c->second);
  }
  for (const TrackedConflict& c : again) {
    ++counters_.newcomers_reverified;
    advise(c, t_now_s, trigger, out);
  }
}

icd::Conflict AdvisoryEngine::conflict_sample(const TrackedConflict& c, bool ended) const {
  const DetectedConflict& d = c.detected;
  const std::int64_t epoch = epoch_ns_.value_or(0);
  const auto data_ns = [epoch](double t_s) { return data_time_ns(epoch, t_s); };
  icd::Conflict s;
  s.conflict_id = d.id;
  s.track_a = d.a;
  s.track_b = d.b;
  if (const TrackState* a = picture_.find(d.a)) s.callsign_a = a->sample.callsign;
  if (const TrackState* b = picture_.find(d.b)) s.callsign_b = b->sample.callsign;
  s.detected_time_ns = data_ns(d.detected_t_s);
  s.los_time_ns = data_ns(d.loss.los_t_s);
  s.los_end_time_ns = data_ns(d.loss.los_end_t_s);
  s.cpa_time_ns = data_ns(d.loss.cpa_t_s);
  s.cpa_h_m = d.loss.cpa_h_m;
  s.cpa_v_m = d.loss.cpa_v_m;
  s.los_lat_deg = d.loss.los_position.lat_deg;
  s.los_lon_deg = d.loss.los_position.lon_deg;
  s.los_alt_m = d.loss.los_alt_m;
  s.category = d.loss.category;
  s.method = d.method;
  s.state = ended ? icd::ConflictState::kEnded : c.state;
  return s;
}

void AdvisoryEngine::apply(const std::vector<BookEvent>& events, EngineOutput& out,
                           const TrackSample* trigger) {
  const double t_now = now_s();
  for (const BookEvent& e : events) {
    const TrackedConflict& c = e.conflict;
    out.conflicts.push_back(conflict_sample(c, e.kind == BookEvent::Kind::kEnd));
    if (e.kind == BookEvent::Kind::kEnd) {
      end_advisory(c.detected.id, out);
      continue;
    }
    const auto published = published_.find(c.detected.id);
    if (c.state == ConflictState::kPredicted) {
      // Asked again at once: the book publishes a conflict only when it is new or changed
      // materially.
      if (advisable(c, t_now)) advise(c, t_now, trigger, out);
      continue;
    }
    if (c.resume_due) {
      advise(c, t_now, trigger, out);
    } else if (published != published_.end()) {
      AdvisoryUpdate resolving = published->second;
      resolving.state = c.state;
      resolving.republication = trigger == nullptr;
      if (trigger != nullptr) {
        resolving.trigger_track_id = trigger->track_id;
        resolving.trigger_time_ns = trigger->time_ns;
        resolving.trigger_arrival_ns = trigger->arrival_ns;
      }
      publish(std::move(resolving), out);
    }
  }
}

policy::Observation AdvisoryEngine::observation_of(const TrackState& track) const {
  const TrackSample& s = track.sample;
  // The type as reported (the track's, else its plan's): the encoder marks an unknown one.
  std::string type = s.aircraft_type;
  if (const icd::FlightPlan* plan = picture_.flight_plan_of(track); type.empty() && plan != nullptr)
    type = plan->aircraft_type;
  return {{s.lat_deg, s.lon_deg}, s.alt_m, s.gs_mps, s.track_deg, s.vs_mps, std::move(type)};
}

bool AdvisoryEngine::in_force(const std::string& callsign, const simulator::AtcCommand& command,
                              double target) const {
  const auto given = clearances_.find(callsign);
  return given != clearances_.end() && same_instruction({given->second.kind, given->second.change},
                                                        given->second.target, command, target);
}

bool AdvisoryEngine::comes_before(const std::string& id, const AdvisoryUpdate& a,
                                  const TrackedConflict& c) const {
  const auto a_resume = resume_order_.find(id);
  if (a_resume == resume_order_.end())
    return c.resume_due || loss_before(a.los_t_s, id, c.detected.loss.los_t_s, c.detected.id);
  if (!c.resume_due) return false;
  const auto c_resume = resume_order_.find(c.detected.id);
  return c_resume == resume_order_.end() || a_resume->second < c_resume->second;
}

AdvisoryEngine::EarlierInstructions AdvisoryEngine::instructions_before(
    const TrackedConflict& c) const {
  EarlierInstructions out;
  struct Plan {
    simulator::AtcCommand command;
    double after_los_s;    ///< the loss of the conflict whose resolution it was verified with
    std::string after_id;  ///< that conflict
    std::string other;     ///< that conflict's pair aircraft not instructed ("" if it is this one)
  };
  std::map<std::string, Plan> partner_commands;
  for (const auto& [id, a] : published_) {
    if (id == c.detected.id || a.ended || a.ranked.empty()) continue;
    if (!comes_before(id, a, c)) continue;
    const PublishedResolution& first = a.ranked.front();
    if (!first.resolution.verified ||
        first.resolution.command.kind == simulator::CommandKind::kNone)
      continue;
    // A command already cleared is in the aircraft's intent: applied again, it would be flown
    // twice (a second descent, a further speed change).
    if (!in_force(first.callsign, first.resolution.command, first.resolution.target))
      out.by_track[first.track_id] = first.resolution.command;
    const std::optional<PartnerCommand>& with = first.resolution.with;
    if (!with || in_force(with->callsign, with->command, with->target)) continue;
    const std::string& other = a.track_a == first.track_id ? a.track_b : a.track_a;
    partner_commands.emplace(
        with->track_id, Plan{with->command, a.los_t_s, id, other == with->track_id ? "" : other});
  }
  // A partner command is advised by one conflict: the partner's with the pair aircraft not
  // instructed, which the instructed one's command cannot end (the partner's conflict with that
  // one may end once it is cleared, before the partner's is); else the partner's next by loss
  // time, as is the command for the pair's other aircraft (else its text alone would name it,
  // and nobody would clear it).
  const auto advised_by = [this](const std::string& track, const Plan& after) {
    const TrackedConflict* next = nullptr;
    for (const auto& [id, k] : book_.conflicts()) {
      if ((k.detected.a != track && k.detected.b != track) ||
          !loss_before(after.after_los_s, after.after_id, k.detected.loss.los_t_s, id))
        continue;
      if (!after.other.empty() && (k.detected.a == after.other || k.detected.b == after.other))
        return id;
      if (next == nullptr ||
          loss_before(k.detected.loss.los_t_s, id, next->detected.loss.los_t_s, next->detected.id))
        next = &k;
    }
    return next == nullptr ? std::string() : next->detected.id;
  };
  for (const auto& [track, plan] : partner_commands) {
    if (out.by_track.count(track) != 0) continue;  // advised already, as its own
    const std::string advisor = advised_by(track, plan);
    if (advisor == c.detected.id) {
      out.planned.emplace(track, plan.command);
      continue;
    }
    // The conflicts whose losses come before that conflict's take it as flown (it is advised
    // after them); every other, and a resume (advised after every conflict), takes it as flown
    // once that conflict gives it (its first resolution may be another, or none may come to
    // give it: then nobody would clear it).
    const auto k = book_.conflicts().find(advisor);
    if (k != book_.conflicts().end() && !c.resume_due &&
        loss_before(c.detected.loss.los_t_s, c.detected.id, k->second.detected.loss.los_t_s,
                    advisor)) {
      out.by_track.emplace(track, plan.command);
      continue;
    }
    const auto given = published_.find(advisor);
    const PublishedResolution* first =
        given != published_.end() ? verified_first(given->second) : nullptr;
    if (first != nullptr && first->track_id == track &&
        same_command(first->resolution.command, plan.command))
      out.by_track.emplace(track, plan.command);
  }
  return out;
}

std::map<std::string, int> AdvisoryEngine::conflict_partners(const TrackedConflict& c) const {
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

std::array<const Trajectory*, 3> AdvisoryEngine::Flown::flights_of(
    const std::string& id, const Trajectory* prediction) const {
  const auto now = substitute.find(id);
  if (now == substitute.end() || now->second == nullptr) return {prediction, nullptr, nullptr};
  const auto later = late.find(id);
  return {now->second, later != late.end() ? later->second : nullptr,
          answered.count(id) != 0 ? nullptr : prediction};
}

const Trajectory* AdvisoryEngine::flown_with_instruction(const std::string& id, Flown& flown) {
  const auto known = flown.substitute.find(id);
  if (known != flown.substitute.end()) return known->second;
  const Trajectory* out = nullptr;
  const auto instruction = flown.instructed.find(id);
  const TrackState* track = instruction == flown.instructed.end() ? nullptr : picture_.find(id);
  if (std::optional<simulator::TrafficAircraft> a =
          track == nullptr ? std::nullopt : aircraft_of(*track)) {
    const double t_s = clock_s(track->sample.time_ns);
    const simulator::PredictionSettings settings{settings_.predict_horizon_s, settings_.dt_s, true};
    if (std::optional<Trajectory> late = predictor_.what_if_at(
            *a, instruction->second, t_s, now_s() + settings_.advice.act_delay_s, settings, nullptr,
            settings_.advice.band)) {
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

std::optional<ConflictPicture> AdvisoryEngine::picture_of(const TrackedConflict& c, double t_now_s,
                                                          Flown& flown) {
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
  const EarlierInstructions earlier = instructions_before(c);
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

  const std::array<std::string, 2> ids{c.detected.a, c.detected.b};
  for (std::size_t m = 0; m < 2; ++m) {
    const TrackState* track = picture_.find(ids.at(m));
    const Trajectory* prediction = monitor_.prediction_of(ids.at(m));
    if (track == nullptr || prediction == nullptr) return std::nullopt;
    std::optional<simulator::TrafficAircraft> a = aircraft_of(*track);
    if (!a) return std::nullopt;  // no flight plan: no command can be flown in fast time
    const Trajectory* own = flown_with_instruction(ids.at(m), flown);
    p.pair.at(m) = PairAircraft{ids.at(m),
                                track->sample.callsign,
                                own != nullptr ? flown.aircraft[ids.at(m)] : *a,
                                clock_s(track->sample.time_ns),
                                own != nullptr ? own : prediction,
                                own != nullptr};
    p.observations.push_back(observation_of(*track));
    if (const auto planned = earlier.planned.find(ids.at(m)); planned != earlier.planned.end())
      p.planned =
          PlannedCommand{m == 0 ? policy::PairMember::kA : policy::PairMember::kB, planned->second};
  }
  // This conflict's own first resolution, a command for each aircraft of the pair: once the
  // first is cleared, the other is advised (and checked again first).
  if (const auto own = published_.find(c.detected.id);
      !p.planned && own != published_.end() && !own->second.ranked.empty()) {
    const PublishedResolution& first = own->second.ranked.front();
    const std::optional<PartnerCommand>& with = first.resolution.with;
    if (first.resolution.verified && with &&
        in_force(first.callsign, first.resolution.command, first.resolution.target) &&
        !in_force(with->callsign, with->command, with->target))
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
  // The partners free to take a command with a pair aircraft's: not instructed, with a plan, as
  // predicted (the neighbours hold the same predictions).
  for (const auto& partner : partners) {
    const std::string& id = partner.first;
    const TrackState* track = picture_.find(id);
    const Trajectory* prediction = monitor_.prediction_of(id);
    if (track == nullptr || prediction == nullptr || flown.instructed.count(id) != 0) continue;
    if (std::optional<simulator::TrafficAircraft> a = aircraft_of(*track))
      p.partners.push_back(PairAircraft{id, track->sample.callsign, std::move(*a),
                                        clock_s(track->sample.time_ns), prediction, false});
  }
  p.neighbours_of = meets;
  return p;
}

void AdvisoryEngine::advise(const TrackedConflict& c, double t_now_s, const TrackSample* trigger,
                            EngineOutput& out) {
  const std::string& id = c.detected.id;
  asked_t_s_[id] = t_now_s;
  held_.erase(id);
  ++counters_.advisories_computed;
  AdvisoryUpdate u;
  u.conflict_id = id;
  u.track_a = c.detected.a;
  u.track_b = c.detected.b;
  u.t_s = t_now_s;
  u.los_t_s = c.detected.loss.los_t_s;
  u.category = c.detected.loss.category;
  u.state = c.state;
  if (trigger != nullptr) {
    u.trigger_track_id = trigger->track_id;
    u.trigger_time_ns = trigger->time_ns;
    u.trigger_arrival_ns = trigger->arrival_ns;
  }
  Flown flown;
  const std::optional<ConflictPicture> p = picture_of(c, t_now_s, flown);
  if (!p) {
    u.basis = Basis::kSearch;  // nothing can be verified without both aircraft's intent
    u.unverified = Unverified::kNoIntent;
    relied_on_.erase(id);
    publish(std::move(u), out);
    return;
  }
  std::vector<Resolution> ranked;
  if (c.resume_due && c.clearance) {
    const policy::PairMember member =
        c.clearance->track_id == c.detected.a ? policy::PairMember::kA : policy::PairMember::kB;
    ranked.push_back(advisor_.verify(*p, member, {simulator::CommandKind::kResume, 0.0}));
    u.basis = Basis::kResume;
    stop_search(id);
  } else {
    Advice advice = advisor_.advise(*p);
    // Stability: the verified first resolution a controller may be acting on stays first while it
    // verifies (a search under way for something else is then not needed).
    const bool kept = keep_verified_first(id, *p, flown, advice.ranked);
    // An earlier conflict near it is being searched: this one is verified with that one's
    // instruction in place, once it is found. Verified without it, its first resolution would be
    // withdrawn when it came.
    const bool held =
        !kept && advice.verified_found() && !verified_first_published(id) && waits_for_earlier(c);
    if (kept) advice.basis = published_.at(id).basis;
    if (held) {
      // Advised again once nothing earlier near it is to come (advise_held), or before as a
      // dependant of the earlier one's advice.
      held_.insert(id);
      for (Resolution& r : advice.ranked) r.verified = false;
      advice.basis = Basis::kPending;
      ++counters_.advice_held_for_earlier;
    } else if (advice.basis == Basis::kPending) {
      start_search(c, *p, flown, advice);
      if (!settings_.search_on_thread) {  // it ran to its end: its result is the advice
        for (const std::unique_ptr<SearchJob>& job : searches_.finished()) advice = job->result();
        searching_.erase(id);
        ++counters_.searches_finished;
      }
    } else {
      stop_search(id);  // this advice supersedes a search under way
    }
    u.basis = advice.basis;
    ranked = std::move(advice.ranked);
    const auto published = published_.find(id);
    if (published != published_.end()) {
      std::vector<Resolution> before;
      for (const PublishedResolution& r : published->second.ranked) before.push_back(r.resolution);
      ranked = keep_published_order(before, std::move(ranked), settings_.hysteresis_q);
    }
  }
  u.unverified = advisor_.why_unverified(*p, u.basis, ranked);
  remember_relied_on(id, *p, flown, ranked);
  for (Resolution& r : ranked) {
    const PairAircraft& who = p->pair.at(r.member == policy::PairMember::kA ? 0 : 1);
    u.ranked.push_back({who.track_id, who.callsign, std::move(r)});
  }
  publish(std::move(u), out);
  if (p->cluster) search_cluster(c, t_now_s, trigger, out);
}

void AdvisoryEngine::start_search(const TrackedConflict& c, const ConflictPicture& p,
                                  const Flown& flown, const Advice& pending) {
  const std::string& id = c.detected.id;
  const std::uint64_t generation = ++generation_[id];
  // What the search reads, held by it: the predictions (shared, so that newer ones may replace
  // them here meanwhile) and the instructed aircraft's flights (copied).
  std::deque<Trajectory> owned = flown.trajectories;
  std::map<const Trajectory*, const Trajectory*> copy_of;
  for (std::size_t i = 0; i < owned.size(); ++i) copy_of[&flown.trajectories[i]] = &owned[i];
  std::vector<std::shared_ptr<const Trajectory>> shared;
  const auto held = [&](const Trajectory* t) -> const Trajectory* {
    if (t == nullptr) return nullptr;
    if (const auto copy = copy_of.find(t); copy != copy_of.end()) return copy->second;
    std::shared_ptr<const Trajectory> s = monitor_.shared_prediction_of(t->id);
    if (s.get() != t) return nullptr;  // neither a prediction nor a flight: never the case
    shared.push_back(std::move(s));
    return t;
  };
  ConflictPicture picture = p;
  picture.neighbours_of = nullptr;
  for (PairAircraft& m : picture.pair) m.prediction = held(m.prediction);
  for (PairAircraft& m : picture.partners) m.prediction = held(m.prediction);
  for (const Trajectory*& t : picture.neighbours) t = held(t);
  std::erase(picture.neighbours, nullptr);
  // Everyone a what-if of the pair or a partner may meet: near their predictions by the reach
  // of the commands searched (an offset, a direct-to cutting a corner, the largest level
  // change), as flown with their instructions.
  const std::vector<std::string> pair{c.detected.a, c.detected.b};
  std::vector<const Trajectory*> around;
  std::vector<const Trajectory*> subjects;
  for (const PairAircraft& m : p.pair) subjects.push_back(m.prediction);
  for (const PairAircraft& m : p.partners) subjects.push_back(m.prediction);
  for (const Trajectory* s : subjects) {
    if (s == nullptr) continue;
    for (const Trajectory* t :
         monitor_.near(*s, p.t_s, p.window_end_s, pair, kSearchReachH_m, kSearchReachV_m)) {
      for (const Trajectory* as_flown : flown.flights_of(t->id, t)) {
        const Trajectory* h = held(as_flown);
        if (h != nullptr && std::find(around.begin(), around.end(), h) == around.end())
          around.push_back(h);
      }
    }
  }
  // A search already under way for the conflict is replaced; the time it began at holds.
  searching_.try_emplace(id, Searching{generation, newest_accepted_ns_, wall_now_ns_})
      .first->second.generation = generation;
  searches_.submit(std::make_unique<SearchJob>(id, generation, std::move(picture), pending,
                                               std::move(shared), std::move(owned), around,
                                               settings_.advice.minima));
}

void AdvisoryEngine::stop_search(const std::string& conflict_id) {
  ++generation_[conflict_id];
  results_.erase(conflict_id);
  if (searching_.erase(conflict_id) != 0) searches_.cancel(conflict_id);
}

EngineOutput AdvisoryEngine::collect_searches(std::size_t at_most) {
  EngineOutput out;
  for (std::unique_ptr<SearchJob>& job : searches_.finished()) {
    const auto search = searching_.find(job->conflict_id());
    // Advised again since it began (or ended): its result is no longer the latest advice.
    if (search == searching_.end() || search->second.generation != job->generation()) continue;
    ++counters_.searches_finished;
    results_[job->conflict_id()] = std::move(job);
  }
  // In the order of the losses: an earlier conflict's instruction is in place for the later.
  std::vector<std::pair<double, std::string>> ready;
  for (auto it = results_.begin(); it != results_.end();) {
    const auto c = book_.conflicts().find(it->first);
    if (c == book_.conflicts().end()) {
      it = results_.erase(it);
      continue;
    }
    ready.emplace_back(c->second.detected.loss.los_t_s, it->first);
    ++it;
  }
  std::sort(ready.begin(), ready.end());
  std::size_t published = 0;
  for (const auto& [los_t_s, id] : ready) {
    if (published == at_most) break;
    const auto held = results_.find(id);
    if (held == results_.end()) continue;
    const auto conflict = book_.conflicts().find(id);
    const auto search = searching_.find(id);
    // Advised again or ended since (publishing an earlier one may have done either).
    if (conflict == book_.conflicts().end() || search == searching_.end() ||
        search->second.generation != held->second->generation() || published_.count(id) == 0) {
      results_.erase(held);
      continue;
    }
    const TrackedConflict c = conflict->second;
    if (waits_for_earlier(c)) continue;
    const std::unique_ptr<SearchJob> job = std::move(held->second);
    results_.erase(held);
    searching_.erase(search);
    // Checked once more on the picture as it is now (newer samples, the spatial index's
    // neighbours rather than the search's): the first resolution published verified must be.
    Flown flown;
    const std::optional<ConflictPicture> p = picture_of(c, now_s(), flown);
    if (!p) continue;
    // Each verified resolution that would come first, until one holds or none is left.
    Advice advice = job->result();
    while (advice.verified_found()) {
      Resolution& first = advice.ranked.front();
      if (check_again(*p, flown, first).verified) break;
      ++counters_.search_results_refuted;
      first.verified = false;
      std::stable_partition(advice.ranked.begin(), advice.ranked.end(),
                            [](const Resolution& r) { return r.verified; });
    }
    AdvisoryUpdate u = published_.at(id);
    u.basis = advice.basis;
    u.t_s = p->t_s;
    u.unverified = advisor_.why_unverified(*p, advice.basis, advice.ranked);
    u.ranked.clear();
    for (const Resolution& r : advice.ranked) {
      const PairAircraft& who = p->pair.at(r.member == policy::PairMember::kA ? 0 : 1);
      u.ranked.push_back({who.track_id, who.callsign, r});
    }
    u.republication = true;
    publish(std::move(u), out);
    ++published;
  }
  return out;
}

std::set<std::string> AdvisoryEngine::involved_with(const std::set<std::string>& instructed) const {
  const double t_now = now_s();
  std::set<std::string> involved = instructed;
  for (const std::string& id : instructed)
    if (const Trajectory* p = monitor_.prediction_of(id))
      for (const Trajectory* t : monitor_.near(*p, t_now, t_now + settings_.predict_horizon_s, {id},
                                               kSearchReachH_m, kSearchReachV_m))
        involved.insert(t->id);
  return involved;
}

bool AdvisoryEngine::verified_first_published(const std::string& conflict_id) const {
  const auto a = published_.find(conflict_id);
  return a != published_.end() && verified_first(a->second) != nullptr;
}

bool AdvisoryEngine::waits_for_earlier(const TrackedConflict& c) const {
  const double t_now = now_s();
  std::optional<std::set<std::string>> involved;  // c's pair and the aircraft near it, on need
  for (const auto& [id, k] : book_.conflicts()) {
    if (id == c.detected.id ||
        !loss_before(k.detected.loss.los_t_s, id, c.detected.loss.los_t_s, c.detected.id))
      continue;
    // Being searched, held itself, or within the advice horizon and not asked yet (an aircraft
    // of it or near it still settling): its advice is still to come.
    const bool to_come =
        searching_.count(id) != 0 || held_.count(id) != 0 ||
        (k.state == ConflictState::kPredicted && !k.resume_due && !k.not_predicted_since_s &&
         asked_t_s_.count(id) == 0 && k.detected.loss.los_t_s - t_now <= settings_.advise_before_s);
    if (!to_come) continue;
    if (!involved) involved = involved_with({c.detected.a, c.detected.b});
    if (involved->count(k.detected.a) != 0 || involved->count(k.detected.b) != 0) return true;
  }
  return false;
}

EngineOutput AdvisoryEngine::advise_held() {
  EngineOutput out;
  const double t_now = now_s();
  std::vector<TrackedConflict> ready;
  for (const std::string& id : held_) {
    const auto c = book_.conflicts().find(id);
    if (c != book_.conflicts().end() && !waits_for_earlier(c->second)) ready.push_back(c->second);
  }
  std::sort(ready.begin(), ready.end(), [](const TrackedConflict& x, const TrackedConflict& y) {
    return loss_before(x.detected.loss.los_t_s, x.detected.id, y.detected.loss.los_t_s,
                       y.detected.id);
  });
  for (const TrackedConflict& c : ready) {
    // Advising one may have advised or ended another of the list.
    const auto now = book_.conflicts().find(c.detected.id);
    if (now == book_.conflicts().end() || held_.count(c.detected.id) == 0) continue;
    advise(now->second, t_now, nullptr, out);
  }
  return out;
}

bool AdvisoryEngine::advise_relied_on(const std::string& conflict_id,
                                      const ConflictPicture& picture, const Flown& flown,
                                      std::vector<Resolution>& ranked) {
  const auto relied = relied_on_.find(conflict_id);
  if (relied == relied_on_.end()) return false;
  if (!ranked.empty() && ranked.front().verified &&
      ranked.front().command.kind == simulator::CommandKind::kNone)
    return false;  // still separated by the instructions advised
  for (const auto& [track_id, command] : relied->second) {
    // Still advised by an earlier conflict (or another instruction now): nothing went.
    if (flown.instructed.count(track_id) != 0) continue;
    const std::size_t m = picture.pair[0].track_id == track_id ? 0 : 1;
    const PairAircraft& own = picture.pair.at(m);
    if (own.track_id != track_id || in_force(own.callsign, command)) continue;
    Resolution r =
        advisor_.verify(picture, m == 0 ? policy::PairMember::kA : policy::PairMember::kB, command);
    if (!r.verified) continue;
    const auto same = [&r](const Resolution& x) {
      return x.member == r.member && same_command(x.command, r.command);
    };
    ranked.erase(std::remove_if(ranked.begin(), ranked.end(), same), ranked.end());
    ranked.insert(ranked.begin(), std::move(r));
    if (ranked.size() > settings_.advice.k) ranked.resize(settings_.advice.k);
    ++counters_.verified_kept;
    return true;
  }
  ++counters_.verified_lost;
  common::log_warn("{}: \"{}\" no longer holds: replaced", conflict_id,
                   published_.at(conflict_id).ranked.front().resolution.text);
  return false;
}

void AdvisoryEngine::remember_relied_on(const std::string& conflict_id,
                                        const ConflictPicture& picture, const Flown& flown,
                                        const std::vector<Resolution>& ranked) {
  if (ranked.empty() || !ranked.front().verified ||
      ranked.front().command.kind != simulator::CommandKind::kNone) {
    relied_on_.erase(conflict_id);
    return;
  }
  Instructions relied;
  for (const PairAircraft& m : picture.pair) {
    const auto i = flown.instructed.find(m.track_id);
    if (m.instructed && i != flown.instructed.end() && !in_force(m.callsign, i->second))
      relied.emplace_back(m.track_id, i->second);
  }
  relied_on_[conflict_id] = std::move(relied);
}

Resolution AdvisoryEngine::check_again(const ConflictPicture& picture, const Flown& flown,
                                       const Resolution& first) {
  const std::size_t m = first.member == policy::PairMember::kA ? 0 : 1;
  // An aircraft an earlier conflict now instructs with the very command this one gives it: that
  // part is given already (and flown in the picture); the rest is checked with it in place.
  const auto given = [&flown](const std::string& track_id, const simulator::AtcCommand& c) {
    const auto i = flown.instructed.find(track_id);
    return i != flown.instructed.end() && same_command(i->second, c);
  };
  const PairAircraft& own = picture.pair.at(m);
  const bool own_given = own.instructed && given(own.track_id, first.command);
  if (own.instructed && !own_given) return Resolution{};
  // A command an earlier conflict's resolution was verified together with is this conflict's to
  // give: a resolution that gives that aircraft another is not kept.
  if (const std::optional<PlannedCommand>& planned = picture.planned) {
    const std::string& track =
        picture.pair.at(planned->member == policy::PairMember::kA ? 0 : 1).track_id;
    const auto other_command = [&](const std::string& id, const simulator::AtcCommand& c) {
      return id == track && !same_command(c, planned->command);
    };
    if (other_command(own.track_id, first.command) ||
        (first.with && other_command(first.with->track_id, first.with->command)))
      return Resolution{};
  }
  const bool with_pair = first.with && first.with->track_id == picture.pair.at(1 - m).track_id;
  const bool with_given = first.with && given(first.with->track_id, first.with->command);
  const policy::PairMember other =
      first.member == policy::PairMember::kA ? policy::PairMember::kB : policy::PairMember::kA;
  const simulator::AtcCommand none{simulator::CommandKind::kNone, 0.0};
  Resolution again;
  if (!first.with || with_given) {
    again = own_given ? advisor_.verify(picture, other, none)
                      : advisor_.verify(picture, first.member, first.command, first.q_value);
  } else if (with_pair) {
    if (picture.pair.at(1 - m).instructed) return Resolution{};
    again = own_given
                ? advisor_.verify(picture, other, first.with->command)
                : advisor_.verify_both(picture, first.member, first.command, first.with->command);
  } else {
    const auto partner = std::find_if(
        picture.partners.begin(), picture.partners.end(),
        [&first](const PairAircraft& a) { return a.track_id == first.with->track_id; });
    if (partner == picture.partners.end()) return Resolution{};
    again = advisor_.verify_jointly(picture, first.member, own_given ? none : first.command,
                                    *partner, first.with->command, first.q_value);
  }
  if (!again.verified) return again;
  // The resolution as published (the same instruction, its text), verified again.
  Resolution kept = first;
  kept.min_h_m = again.min_h_m;
  kept.min_v_m = again.min_v_m;
  kept.prediction_ok = again.prediction_ok;
  return kept;
}

bool AdvisoryEngine::keep_verified_first(const std::string& conflict_id,
                                         const ConflictPicture& picture, const Flown& flown,
                                         std::vector<Resolution>& ranked) {
  const auto published = published_.find(conflict_id);
  if (published == published_.end() || published->second.ranked.empty()) return false;
  const Resolution& first = published->second.ranked.front().resolution;
  // Cleared already, it is in the plan the conflict is predicted with: not a resolution any more.
  if (in_force(published->second.ranked.front().callsign, first.command, first.target))
    return false;
  if (first.verified && first.command.kind == simulator::CommandKind::kNone)
    return advise_relied_on(conflict_id, picture, flown, ranked);
  // A resume is advised again as it comes.
  if (!first.verified || first.command.kind == simulator::CommandKind::kResume) return false;
  const auto is_first = [&first](const Resolution& r) {
    return r.member == first.member && same_command(r.command, first.command);
  };
  if (!ranked.empty() && is_first(ranked.front()) && ranked.front().verified)
    return false;  // the new advice agrees
  // Checked again as it was verified: alone, or with the other command it was verified with.
  Resolution again = check_again(picture, flown, first);
  if (!again.verified) {
    ++counters_.verified_lost;
    // A controller may have been about to clear it.
    common::log_warn(
        "{}: \"{}\" no longer verifies (the pair's closest approach with it {:.0f} m, "
        "{:.0f} m): replaced",
        conflict_id, first.text, again.min_h_m.value_or(-1.0), again.min_v_m.value_or(-1.0));
    return false;
  }
  ranked.erase(std::remove_if(ranked.begin(), ranked.end(), is_first), ranked.end());
  ranked.insert(ranked.begin(), std::move(again));
  if (ranked.size() > settings_.advice.k) ranked.resize(settings_.advice.k);
  ++counters_.verified_kept;
  return true;
}

void AdvisoryEngine::search_cluster(const TrackedConflict& c, double t_now_s,
                                    const TrackSample* trigger, EngineOutput& out) {
  const bool outermost = clustering_.empty();
  clustering_.insert(c.detected.id);
  std::vector<TrackedConflict> others;
  const std::set<std::string> pair{c.detected.a, c.detected.b};
  for (const auto& [id, other] : book_.conflicts()) {
    if (other.state != ConflictState::kPredicted || other.resume_due) continue;
    if (published_.count(id) == 0 || clustering_.count(id) != 0) continue;
    if (pair.count(other.detected.a) != 0 || pair.count(other.detected.b) != 0)
      others.push_back(other);
  }
  for (const TrackedConflict& o : others) {
    if (!clustering_.insert(o.detected.id).second) continue;  // done further down already
    advise(o, t_now_s, trigger, out);
  }
  if (outermost) clustering_.clear();
}

namespace {

// What an advisory instructs, by track: its first verified resolution's command, and the one
// given with it (the partner's next conflict advises it, instructions_before).
Instructions instructions_of(const AdvisoryUpdate& a) {
  Instructions out;
  const PublishedResolution* first = verified_first(a);
  if (first == nullptr) return out;
  out.emplace_back(first->track_id, first->resolution.command);
  if (first->resolution.with)
    out.emplace_back(first->resolution.with->track_id, first->resolution.with->command);
  return out;
}

bool same_instructions(const Instructions& x, const Instructions& y) {
  return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const auto& a, const auto& b) {
    return a.first == b.first && a.second.kind == b.second.kind &&
           a.second.change == b.second.change;
  });
}

}  // namespace

std::size_t AdvisoryEngine::unverified_conflicts() const {
  return static_cast<std::size_t>(
      std::count_if(published_.begin(), published_.end(), [](const auto& entry) {
        const Unverified u = entry.second.unverified;
        return u != Unverified::kNone && u != Unverified::kSearching;
      }));
}

void AdvisoryEngine::publish(AdvisoryUpdate update, EngineOutput& out) {
  const auto known = published_.find(update.conflict_id);
  Instructions instructions_before;
  if (known != published_.end()) {
    const AdvisoryUpdate& before = known->second;
    instructions_before = instructions_of(before);
    std::vector<Resolution> a, b;
    for (const PublishedResolution& r : before.ranked) a.push_back(r.resolution);
    for (const PublishedResolution& r : update.ranked) b.push_back(r.resolution);
    if (same_content(a, b) && before.state == update.state && before.basis == update.basis &&
        before.unverified == update.unverified)
      return;                               // nothing a controller would see has changed
    if (update.trigger_track_id.empty()) {  // a time-driven update keeps the original trigger
      update.trigger_track_id = before.trigger_track_id;
      update.trigger_time_ns = before.trigger_time_ns;
      update.trigger_arrival_ns = before.trigger_arrival_ns;
      update.republication = !update.trigger_track_id.empty();
    }
  }
  const Instructions instructions = instructions_of(update);
  const bool changed_instructions = !same_instructions(instructions_before, instructions);
  // The conflicts it came before, as it was and as it is (its place among resumes changes only
  // with its instructions).
  std::set<std::string> after_it;
  if (changed_instructions) after_it = followers(update.conflict_id);
  published_[update.conflict_id] = update;
  if (update.basis == Basis::kResume && !update.ranked.empty() &&
      update.ranked.front().resolution.verified) {
    if (resume_order_.count(update.conflict_id) == 0)
      resume_order_[update.conflict_id] = ++resumes_published_;
  } else {
    resume_order_.erase(update.conflict_id);
  }
  out.advisories.push_back(update);
  if (changed_instructions) {
    after_it.merge(followers(update.conflict_id));
    // Whom it instructed before matters as much as whom it instructs now.
    Instructions changed = instructions_before;
    changed.insert(changed.end(), instructions.begin(), instructions.end());
    // Its sample caused the dependants' new advice too; a republication's (a search's result, a
    // held advice let go) did not cause theirs now: each keeps its own trigger (a dependant
    // advised again with a sample 2.6 s old read as that sample's first advice).
    TrackSample trigger;
    trigger.track_id = update.trigger_track_id;
    trigger.time_ns = update.trigger_time_ns;
    trigger.arrival_ns = update.trigger_arrival_ns;
    reverify_dependants(update.conflict_id, changed, after_it,
                        trigger.track_id.empty() || update.republication ? nullptr : &trigger, out);
  }
}

AdvisoryEngine::Reach AdvisoryEngine::reach_of(const simulator::AtcCommand& command) {
  switch (command.kind) {
    case simulator::CommandKind::kNone:
      return {};
    case simulator::CommandKind::kClimb:
    case simulator::CommandKind::kDescend:
      return {kLevelChangeReachH * std::abs(command.change), std::abs(command.change)};
    default:
      return {kSearchReachH_m, kSearchReachV_m};
  }
}

bool AdvisoryEngine::bears_on(const Instructions& changed, const AdvisoryUpdate& d,
                              const std::map<std::string, Reach>& instructed_reach) const {
  std::map<std::string, Reach> own{{d.track_a, {}}, {d.track_b, {}}};
  if (d.ranked.empty() || !d.ranked.front().resolution.verified) {
    for (auto& [track, reach] : own) reach = {kSearchReachH_m, kSearchReachV_m};
  } else {
    for (const PublishedResolution& r : d.ranked) {
      if (!r.resolution.verified) continue;
      own[r.track_id].grow(reach_of(r.resolution.command));
      if (const std::optional<PartnerCommand>& with = r.resolution.with)
        own[with->track_id].grow(reach_of(with->command));
    }
  }
  for (auto& [track, reach] : own)
    if (const auto f = instructed_reach.find(track); f != instructed_reach.end())
      reach.grow(f->second);
  const double t_now = now_s();
  const double window_end_s =
      std::max(d.los_t_s + ConflictBook::kEndAfterCpaS, t_now + settings_.monitor.detect_horizon_s);
  const simulator::SeparationMinima& minima = settings_.advice.minima;
  for (const auto& [track, command] : changed) {
    if (own.count(track) != 0) return true;
    const Trajectory* x = monitor_.prediction_of(track);
    if (x == nullptr) continue;  // gone: it meets no one
    const Reach rx = reach_of(command);
    for (const auto& [id, reach] : own) {
      const Trajectory* y = monitor_.prediction_of(id);
      if (y == nullptr) continue;
      const simulator::SeparationMinima grown{minima.horizontal_m + rx.h_m + reach.h_m,
                                              minima.vertical_m + rx.v_m + reach.v_m};
      if (simulator::any_loss(*x, *y, t_now, window_end_s, grown)) return true;
    }
  }
  return false;
}

std::set<std::string> AdvisoryEngine::followers(const std::string& conflict_id) const {
  std::set<std::string> out;
  const auto x = published_.find(conflict_id);
  if (x == published_.end()) return out;
  for (const auto& [id, c] : book_.conflicts())
    if (id != conflict_id && published_.count(id) != 0 && comes_before(conflict_id, x->second, c))
      out.insert(id);
  return out;
}

void AdvisoryEngine::reverify_dependants(const std::string& conflict_id,
                                         const Instructions& changed,
                                         const std::set<std::string>& after_it,
                                         const TrackSample* trigger, EngineOutput& out) {
  const double t_now = now_s();
  std::map<std::string, Reach> instructed_reach;  // every other advisory's instructions
  for (const auto& [id, a] : published_)
    if (id != conflict_id)
      for (const auto& [track, command] : instructions_of(a))
        instructed_reach[track].grow(reach_of(command));
  std::vector<std::string> dependants;
  for (const std::string& id : after_it) {
    const auto a = published_.find(id);
    if (a != published_.end() && !a->second.ended && bears_on(changed, a->second, instructed_reach))
      dependants.push_back(id);
  }
  for (const std::string& id : dependants) {
    const auto c = book_.conflicts().find(id);
    // A resume is an instruction too: verified before an earlier conflict's resume came, it
    // was cleared with it, and both aircraft flew back to one level.
    if (c == book_.conflicts().end() ||
        (c->second.state != ConflictState::kPredicted && !c->second.resume_due))
      continue;
    ++counters_.dependants_reverified;
    const TrackedConflict conflict = c->second;  // advise() may change the book's entry
    advise(conflict, t_now, trigger, out);
  }
}

void AdvisoryEngine::end_advisory(const std::string& conflict_id, EngineOutput& out) {
  asked_t_s_.erase(conflict_id);
  held_.erase(conflict_id);
  relied_on_.erase(conflict_id);
  stop_search(conflict_id);
  generation_.erase(conflict_id);
  const auto known = published_.find(conflict_id);
  if (known == published_.end()) return;
  const Instructions lapsed = instructions_of(known->second);  // they hold no longer
  const std::set<std::string> after_it = followers(conflict_id);
  resume_order_.erase(conflict_id);
  AdvisoryUpdate ended = std::move(known->second);
  ended.state = ConflictState::kEnded;
  ended.ended = true;
  published_.erase(known);
  out.advisories.push_back(ended);
  if (!lapsed.empty()) reverify_dependants(ended.conflict_id, lapsed, after_it, nullptr, out);
}

namespace {

// Whether two plans give the predictor the same intent (their times may differ).
bool same_intent(const icd::FlightPlan& a, const icd::FlightPlan& b) {
  if (a.route.size() != b.route.size()) return false;
  for (std::size_t i = 0; i < a.route.size(); ++i)
    if (a.route[i].name != b.route[i].name || a.route[i].lat_deg != b.route[i].lat_deg ||
        a.route[i].lon_deg != b.route[i].lon_deg)
      return false;
  return a.aircraft_type == b.aircraft_type && a.active_waypoint == b.active_waypoint &&
         a.cleared_alt_m == b.cleared_alt_m && a.cleared_cas_mps == b.cleared_cas_mps &&
         a.offset_m == b.offset_m;
}

}  // namespace

EngineOutput AdvisoryEngine::on_track_ended(const std::string& track_id) {
  EngineOutput out;
  picture_.remove_track(track_id);
  prediction_made_t_s_.erase(track_id);
  apply(book_.on_detection(monitor_.remove(track_id), now_s(), ConflictBook::Ends::kAtOnce), out);
  apply(book_.on_aircraft_gone(track_id), out);
  return out;
}

std::optional<std::string> AdvisoryEngine::on_flight_plan(const icd::FlightPlan& plan) {
  const icd::FlightPlan* before = picture_.flight_plan(plan.callsign);
  const bool changed = before == nullptr || !same_intent(*before, plan);
  if (std::optional<std::string> refused = picture_.set_flight_plan(plan)) return refused;
  clock_s(plan.time_ns);
  // With no clearance in force the plan's level is the filed one, which a resume returns to.
  if (clearances_.count(plan.callsign) == 0) {
    const auto known = filed_alt_m_.find(plan.callsign);
    if (known == filed_alt_m_.end())
      filed_alt_m_[plan.callsign] = {plan.cleared_alt_m, plan.time_ns, std::nullopt};
    else if (known->second.alt_m != plan.cleared_alt_m)
      known->second = {plan.cleared_alt_m, plan.time_ns, known->second.alt_m};
  }
  if (changed) intent_changed_.insert(plan.callsign);
  return std::nullopt;
}

EngineOutput AdvisoryEngine::predict_new_plans() {
  EngineOutput out;
  const std::vector<std::string> changed(intent_changed_.begin(), intent_changed_.end());
  for (const std::string& callsign : changed) {
    const TrackState* track = track_flying(callsign, callsign);
    if (track == nullptr) {
      intent_changed_.erase(callsign);  // predicted at its first sample
    } else if (picture_.flight_plan_of(*track) != nullptr) {
      predict(*track, out);  // which takes it out of intent_changed_
    }
    // A plan that ended brings no manoeuvre: the aircraft is predicted without it at its next
    // sample (a scenario's plans and tracks end together, and predicted by straight line for the
    // instant between, its aircraft showed conflicts that were never there).
  }
  return out;
}

const TrackState* AdvisoryEngine::track_flying(const std::string& callsign,
                                               const std::string& track_id) const {
  const TrackState* track = picture_.find(track_id);
  if (track != nullptr && track->sample.callsign == callsign) return track;
  for (const auto& [id, t] : picture_.tracks())
    if (t.sample.callsign == callsign) return &t;
  return nullptr;
}

void AdvisoryEngine::on_flight_plan_ended(const std::string& callsign) {
  picture_.remove_flight_plan(callsign);
  filed_alt_m_.erase(callsign);
  intent_changed_.insert(callsign);
}

EngineOutput AdvisoryEngine::on_clearance(const icd::Clearance& clearance) {
  const std::int64_t issued_time_ns = clearance.issued_time_ns;
  const ClearanceInForce c{clearance.callsign, clearance.track_id,    clearance.kind,
                           clearance.change,   clearance.conflict_id, clock_s(issued_time_ns),
                           clearance.target,   clearance.waypoint};
  clearances_[c.callsign] = c;
  // A plan that already flew it may have come first (another topic, another writer): the level
  // it showed is the clearance's, not the filed one.
  if (const auto filed = filed_alt_m_.find(c.callsign); filed != filed_alt_m_.end() &&
                                                        filed->second.before &&
                                                        filed->second.since_ns >= issued_time_ns)
    filed->second = {*filed->second.before, issued_time_ns, std::nullopt};
  intent_changed_.insert(c.callsign);
  EngineOutput out;
  const std::vector<BookEvent> events = book_.on_clearance(c);
  // Its aircraft is predicted with it at once, not at its next sample, before anything is
  // advised again: the conflicts it resolves and any it leads into (a pop-up conflict) change
  // now, and no advice is computed from its prediction without it (a conflict it resolves was
  // advised "no further instruction" an instant before it ended).
  if (const TrackState* track = track_flying(c.callsign, c.track_id)) predict(*track, out);
  apply(events, out);
  return out;
}

void AdvisoryEngine::on_clearance_ended(const std::string& callsign) {
  clearances_.erase(callsign);
  book_.on_clearance_ended(callsign);
}

bool AdvisoryEngine::settled(const TrackedConflict& c) const {
  if (settings_.settle_s <= 0.0) return true;  // advised from the first samples
  const std::optional<std::int64_t> now = picture_.data_time_ns();
  if (!now) return false;
  const auto settled_track = [&](const std::string& id) {
    const TrackState* track = picture_.find(id);
    return track != nullptr && seconds_since(track->first_time_ns, *now) >= settings_.settle_s;
  };
  if (!settled_track(c.detected.a) || !settled_track(c.detected.b)) return false;
  // And the aircraft near the pair: a conflict of theirs with an earlier loss may be advisable
  // only once they have settled, and advised first it would change this one's advice.
  const double t_now = now_s();
  for (const std::string& id : {c.detected.a, c.detected.b})
    if (const Trajectory* p = monitor_.prediction_of(id))
      for (const Trajectory* t :
           monitor_.near(*p, t_now, c.detected.loss.los_t_s + ConflictBook::kEndAfterCpaS,
                         {c.detected.a, c.detected.b}))
        if (!settled_track(t->id)) return false;
  return true;
}

std::int64_t AdvisoryEngine::processed_through_ns(std::int64_t wall_now_ns) const {
  std::int64_t through = newest_accepted_ns_;
  for (const auto& [id, search] : searching_)
    through = std::min(through, search.began_data_ns +
                                    std::max<std::int64_t>(0, wall_now_ns - search.began_wall_ns));
  return through;
}

EngineOutput AdvisoryEngine::tick(std::int64_t wall_now_ns) {
  wall_now_ns_ = std::max(wall_now_ns_, wall_now_ns);
  EngineOutput out;
  const double silent_s = static_cast<double>(wall_now_ns - last_accepted_wall_ns_) * 1e-9;
  if (last_accepted_wall_ns_ != 0 && silent_s >= settings_.input_timeout_s) {
    if (!timed_out_) {
      timed_out_ = true;
      apply(book_.end_all(), out);
      for (auto it = published_.begin(); it != published_.end();) end_advisory((it++)->first, out);
    }
    return out;
  }
  for (const std::string& id : picture_.drop_stale()) {
    prediction_made_t_s_.erase(id);
    apply(book_.on_detection(monitor_.remove(id), now_s(), ConflictBook::Ends::kAtOnce), out);
    apply(book_.on_aircraft_gone(id), out);
  }
  // A track silent for input_timeout_s of wall time is gone too, whatever the data clock says:
  // the median clock would otherwise stand still once most tracks fell silent.
  std::vector<std::string> silent;
  for (const auto& [id, track] : picture_.tracks())
    if (static_cast<double>(wall_now_ns - track.sample.arrival_ns) * 1e-9 >=
        settings_.input_timeout_s)
      silent.push_back(id);
  for (const std::string& id : silent) out.append(on_track_ended(id));
  apply(book_.advance(now_s()), out);
  out.append(collect_searches());
  out.append(advise_held());
  return out;
}

}  // namespace atc::service
