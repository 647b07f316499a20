// The world a conflict's advice is verified in: its pair and the aircraft around it, each as
// predicted, or flying the instruction an earlier conflict's first resolution gives it.
#pragma once

#include <array>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "atc/policy/policy.hpp"
#include "atc/service/advisory_ledger.hpp"
#include "atc/service/conflict_book.hpp"
#include "atc/service/conflict_monitor.hpp"
#include "atc/service/engine_settings.hpp"
#include "atc/service/intent_book.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/service_clock.hpp"
#include "atc/service/track_picture.hpp"
#include "atc/simulator/trajectory.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::service {

/// Earlier conflicts' instructions and the aircraft flown with them so far, kept alive while a
/// picture made with them is used.
struct InstructedFlights {
  std::map<std::string, simulator::AtcCommand> instructed;  ///< by track id
  std::deque<simulator::Trajectory> trajectories;
  std::map<std::string, simulator::TrafficAircraft> aircraft;
  std::map<std::string, const simulator::Trajectory*> substitute;  ///< null: not flown
  /// The same flights with the instruction begun the time to act after the picture's time,
  /// when it may be cleared and flown at the latest (absent: not flown so).
  std::map<std::string, const simulator::Trajectory*> late;
  /// Instructed aircraft in a conflict with a pair aircraft whose loss comes first: that
  /// conflict's advice answers for the two, with the instruction in place.
  std::set<std::string> answered;
  /// How aircraft `id` is checked against: its flights with its instruction if flown (the later
  /// may be null), and `prediction`, unless it is answered for. An instruction not cleared yet
  /// may never be flown: its conflict may end first, resolved by another's clearance, and a
  /// resolution verified only with it in place was lost then.
  std::array<const simulator::Trajectory*, 3> flights_of(
      const std::string& id, const simulator::Trajectory* prediction) const;
};

/// Not thread-safe: the engine's. Everything it is given must outlive it, and it must outlive
/// the pictures it makes (their neighbours_of calls it).
class WhatIfWorld {
 public:
  WhatIfWorld(const EngineSettings& settings, const TrackPicture& picture,
              const ConflictMonitor& monitor, const ConflictBook& book, const IntentBook& intents,
              const AdvisoryLedger& ledger, const ServiceClock& clock,
              simulator::TrajectoryPredictor& predictor)
      : settings_(settings),
        picture_(picture),
        monitor_(monitor),
        book_(book),
        intents_(intents),
        ledger_(ledger),
        clock_(clock),
        predictor_(predictor) {}

  /// Conflict c's picture at t_now_s, with the earlier conflicts' instructions (`flown` keeps
  /// their flights): nullopt when an aircraft of the pair has no track, prediction or plan (no
  /// command can be flown in fast time).
  std::optional<ConflictPicture> picture_of(const TrackedConflict& c, double t_now_s,
                                            InstructedFlights& flown);
  /// The aircraft `id` flying its instruction in `flown` (flown on first need, from its sample
  /// on and from the time to act later: flown.late), or nullptr when it has none or it cannot
  /// be flown.
  const simulator::Trajectory* flown_with_instruction(const std::string& id,
                                                      InstructedFlights& flown);

 private:
  /// The aircraft in another predicted conflict with c's track_a (bit 1), track_b (bit 2) or
  /// both (3: c's pair is in a cluster).
  std::map<std::string, int> conflict_partners(const TrackedConflict& c) const;
  /// The latest window end (loss + ConflictBook::kEndAfterCpaS) of the predicted conflicts whose
  /// losses come after c's and that involve an aircraft of c's pair or one of its `partners`
  /// (0 if none): they are checked with c's instructions as flown.
  double later_windows_end(const TrackedConflict& c,
                           const std::map<std::string, int>& partners) const;
  policy::Observation observation_of(const TrackState& track) const;

  const EngineSettings& settings_;
  const TrackPicture& picture_;
  const ConflictMonitor& monitor_;
  const ConflictBook& book_;
  const IntentBook& intents_;
  const AdvisoryLedger& ledger_;
  const ServiceClock& clock_;
  simulator::TrajectoryPredictor& predictor_;
};

}  // namespace atc::service
