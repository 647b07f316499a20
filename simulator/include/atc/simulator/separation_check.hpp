// The one separation check of the decision process, shared by the trainer and the service.
#pragma once

#include <span>

#include "atc/simulator/conflict_detection.hpp"
#include "atc/simulator/separation_minima.hpp"
#include "atc/simulator/trajectory.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::simulator {

/// What the check found for the pair over its window.
struct SeparationVerdict {
  bool separated = false;     ///< no loss of separation involving a or b in the window
  bool prediction_ok = true;  ///< false if a pair aircraft's prediction failed (then not separated)
  PairSeparation pair;        ///< the pair's own closest approach over the window
};

/// PAPER_NOTES, Decision process: given the pair (each with the commands in force already in its
/// intent), the neighbours' predictions (never commanded: cached, re-used across calls, on the
/// grid t0_s + k dt), and a window [t_from_s, t_to_s], does any loss of separation involve the
/// pair, with each other or with anyone? Commands stay in force to the end of the window;
/// separation is checked continuously between samples. The pair is predicted from t0_s.
SeparationVerdict check_pair_separation(TrajectoryPredictor& predictor, const TrafficAircraft& a,
                                        const TrafficAircraft& b,
                                        std::span<const Trajectory* const> neighbours, double t0_s,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima = {});

/// The same with the pair's trajectories already predicted (a what-if re-uses one of them).
SeparationVerdict check_pair_separation(const Trajectory& a, const Trajectory& b,
                                        std::span<const Trajectory* const> neighbours,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima = {});

/// The same where only `a` flies something new (a command, or an instruction not yet flown):
/// the pair with each other and `a` with the neighbours are judged at `minima`, and `b`, which
/// flies as predicted, with the neighbours at `b_minima`. A service verifies a what-if with a
/// buffer beyond the minima and judges what the command does not change as its detection does:
/// b passing a neighbour inside the buffer but outside the minima is no conflict, and no command
/// to a must resolve it.
SeparationVerdict check_pair_separation(const Trajectory& a, const Trajectory& b,
                                        std::span<const Trajectory* const> neighbours,
                                        double t_from_s, double t_to_s,
                                        const SeparationMinima& minima,
                                        const SeparationMinima& b_minima);

}  // namespace atc::simulator
