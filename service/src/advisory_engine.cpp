// The advisory service's inputs, each taken to its part: the picture, the intents, the
// predictions and the conflicts' book; what they change goes to the advice scheduler.
#include "atc/service/advisory_engine.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace atc::service {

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

// The track of the aircraft with this call sign (`track_id` tried first), or nullptr.
const TrackState* track_flying(const TrackPicture& picture, const std::string& callsign,
                               const std::string& track_id) {
  const TrackState* track = picture.find(track_id);
  if (track != nullptr && track->sample.callsign == callsign) return track;
  for (const auto& [id, t] : picture.tracks())
    if (t.sample.callsign == callsign) return &t;
  return nullptr;
}

}  // namespace

AdvisoryEngine::AdvisoryEngine(EngineSettings settings, const policy::Policy* policy)
    : settings_(std::move(settings)),
      clock_(settings_.dt_s),
      picture_(settings_.picture),
      monitor_(settings_.monitor),
      book_(settings_.end_hold_s),
      intents_(picture_, clock_, settings_.advice.band, settings_.predict_horizon_s),
      predictions_(settings_, picture_, intents_, clock_, predictor_),
      advice_(settings_, policy, picture_, monitor_, book_, intents_, clock_, predictor_,
              counters_) {}

EngineOutput AdvisoryEngine::on_track(const TrackSample& sample, std::int64_t wall_now_ns) {
  EngineOutput out;
  if (held_) {
    const TrackSample held = *std::exchange(held_, std::nullopt);
    // The feed goes on from the held sample: the old picture was silent for the input timeout.
    const double before_held_s = static_cast<double>(held.time_ns - sample.time_ns) * 1e-9;
    if (before_held_s <= settings_.picture.max_ahead_s) time_out(out);
    take(held, wall_now_ns, out);  // else refused: too far ahead
  }
  if (settings_.fast_time && after_silence(sample)) {
    held_ = sample;
    clock_.input_at(wall_now_ns);
  } else {
    take(sample, wall_now_ns, out);
  }
  return out;
}

bool AdvisoryEngine::after_silence(const TrackSample& sample) const {
  const std::optional<std::int64_t> clock_ns = picture_.data_time_ns();
  if (!clock_ns || clock_.newest_accepted_ns() == 0) return false;
  const double after_newest_s =
      static_cast<double>(sample.time_ns - clock_.newest_accepted_ns()) * 1e-9;
  const double ahead_s = static_cast<double>(sample.time_ns - *clock_ns) * 1e-9;
  return after_newest_s >= settings_.input_timeout_s && ahead_s > settings_.picture.max_ahead_s;
}

void AdvisoryEngine::take(const TrackSample& sample, std::int64_t wall_now_ns, EngineOutput& out) {
  const OfferResult offered = picture_.offer(sample, wall_now_ns);
  clock_.input_at(wall_now_ns);
  if (!offered.is_accepted()) return;
  clock_.accepted(sample.time_ns, wall_now_ns);
  timed_out_ = false;
  predict(offered.track(), out);
  advice_.advise_due(sample.track_id, AdviceTrigger::of(sample), out);
}

void AdvisoryEngine::time_out(EngineOutput& out) {
  timed_out_ = true;
  advice_.apply(book_.end_all(), out);
  advice_.end_all(out);
  std::vector<std::string> ids;
  ids.reserve(picture_.size());
  for (const auto& [id, track] : picture_.tracks()) ids.push_back(id);
  for (const std::string& id : ids) out.append(on_track_ended(id));
}

void AdvisoryEngine::predict(const TrackState& track, EngineOutput& out) {
  const std::string& id = track.sample.track_id;
  const simulator::Trajectory* current = monitor_.prediction_of(id);
  Renewal renewal = predictions_.renew(track, current);
  if (renewal.kind == Renewal::Kind::kConforms) {
    ++counters_.conforming_samples;
    return;
  }
  if (renewal.kind == Renewal::Kind::kUnpredictable) {
    ++counters_.unpredictable;
    return;
  }
  ++counters_.predictions;
  const double t = clock_.at(track.sample.time_ns);
  const std::vector<ConflictEvent> events =
      monitor_.update(id, std::move(renewal.prediction), renewal.method, t);
  // A prediction renewed for a new intent (a plan, a clearance) ends what it clears at once;
  // one renewed for the track (its noise, its age) holds it (ConflictBook).
  const AdviceTrigger trigger = AdviceTrigger::of(track.sample);
  advice_.apply(book_.on_detection(events, t,
                                   renewal.for_intent ? ConflictBook::Ends::kAtOnce
                                                      : ConflictBook::Ends::kAfterHold),
                out, &trigger);
  // An aircraft new to the picture may stand in the way of advice verified without it.
  if (current == nullptr) advice_.reverify_near(id, t, &trigger, out);
}

void AdvisoryEngine::forget_track(const std::string& track_id, EngineOutput& out) {
  predictions_.forget_track(track_id);
  advice_.apply(book_.on_detection(monitor_.remove(track_id), clock_.now_s(picture_),
                                   ConflictBook::Ends::kAtOnce),
                out);
  advice_.apply(book_.on_aircraft_gone(track_id), out);
}

EngineOutput AdvisoryEngine::on_track_ended(const std::string& track_id) {
  EngineOutput out;
  picture_.remove_track(track_id);
  forget_track(track_id, out);
  return out;
}

std::optional<std::string> AdvisoryEngine::on_flight_plan(const icd::FlightPlan& plan) {
  const icd::FlightPlan* before = picture_.flight_plan(plan.callsign);
  const bool changed = before == nullptr || !same_intent(*before, plan);
  if (std::optional<std::string> refused = picture_.set_flight_plan(plan)) return refused;
  clock_.at(plan.time_ns);
  // With no clearance in force the plan's level is the filed one, which a resume returns to.
  intents_.on_flight_plan(plan);
  if (changed) predictions_.intent_changed(plan.callsign);
  return std::nullopt;
}

EngineOutput AdvisoryEngine::predict_new_plans() {
  EngineOutput out;
  for (const std::string& callsign : predictions_.changed_intents()) {
    const TrackState* track = track_flying(picture_, callsign, callsign);
    if (track == nullptr) {
      predictions_.forget_intent(callsign);  // predicted at its first sample
    } else if (picture_.flight_plan_of(*track) != nullptr) {
      predict(*track, out);  // which takes it out of the changed intents
    }
    // A plan that ended brings no manoeuvre: the aircraft is predicted without it at its next
    // sample (a scenario's plans and tracks end together, and predicted by straight line for the
    // instant between, its aircraft showed conflicts that were never there).
  }
  return out;
}

void AdvisoryEngine::on_flight_plan_ended(const std::string& callsign) {
  picture_.remove_flight_plan(callsign);
  intents_.on_flight_plan_ended(callsign);
  predictions_.intent_changed(callsign);
}

EngineOutput AdvisoryEngine::on_clearance(const icd::Clearance& clearance) {
  const std::int64_t issued_time_ns = clearance.issued_time_ns;
  const ClearanceInForce c{clearance.callsign, clearance.track_id,    clearance.kind,
                           clearance.change,   clearance.conflict_id, clock_.at(issued_time_ns),
                           clearance.target,   clearance.waypoint};
  intents_.on_clearance(c, issued_time_ns);
  predictions_.intent_changed(c.callsign);
  EngineOutput out;
  const std::vector<BookEvent> events = book_.on_clearance(c);
  // Its aircraft is predicted with it at once, not at its next sample, before anything is
  // advised again: the conflicts it resolves and any it leads into (a pop-up conflict) change
  // now, and no advice is computed from its prediction without it (a conflict it resolves was
  // advised "no further instruction" an instant before it ended).
  if (const TrackState* track = track_flying(picture_, c.callsign, c.track_id))
    predict(*track, out);
  advice_.apply(events, out);
  return out;
}

void AdvisoryEngine::on_clearance_ended(const std::string& callsign) {
  intents_.on_clearance_ended(callsign);
  book_.on_clearance_ended(callsign);
}

EngineOutput AdvisoryEngine::collect_searches(std::size_t at_most) {
  return advice_.collect_searches(at_most);
}

std::int64_t AdvisoryEngine::processed_through_ns(std::int64_t wall_now_ns) const {
  // A held sample is all the work there is on it until the next comes.
  const std::int64_t newest_ns =
      std::max(clock_.newest_accepted_ns(), held_ ? held_->time_ns : std::int64_t{0});
  return advice_.ledger().processed_through_ns(newest_ns, wall_now_ns);
}

EngineOutput AdvisoryEngine::tick(std::int64_t wall_now_ns) {
  clock_.input_at(wall_now_ns);
  EngineOutput out;
  const std::int64_t last_accepted_ns = clock_.last_accepted_wall_ns();
  const double silent_s = static_cast<double>(wall_now_ns - last_accepted_ns) * 1e-9;
  if (last_accepted_ns != 0 && silent_s >= settings_.input_timeout_s) {
    if (!timed_out_) time_out(out);
    return out;
  }
  for (const std::string& id : picture_.drop_stale()) forget_track(id, out);
  // A track silent for input_timeout_s of wall time is gone too, whatever the data clock says:
  // the median clock would otherwise stand still once most tracks fell silent. So is one
  // track_timeout_s of data time behind the newest sample accepted: replayed faster than real
  // time (atc-shadow run), a night's few tracks, half of them gone, held the median back until
  // every new sample was refused as too far ahead of it (57 of the Kansai night's 3,030).
  std::vector<std::string> silent;
  const std::int64_t newest_ns = clock_.newest_accepted_ns();
  for (const auto& [id, track] : picture_.tracks())
    if (static_cast<double>(wall_now_ns - track.sample.arrival_ns) * 1e-9 >=
            settings_.input_timeout_s ||
        static_cast<double>(newest_ns - track.sample.time_ns) * 1e-9 >
            settings_.picture.track_timeout_s)
      silent.push_back(id);
  for (const std::string& id : silent) out.append(on_track_ended(id));
  advice_.apply(book_.advance(clock_.now_s(picture_)), out);
  out.append(advice_.collect_searches(std::numeric_limits<std::size_t>::max()));
  out.append(advice_.advise_held());
  return out;
}

}  // namespace atc::service
