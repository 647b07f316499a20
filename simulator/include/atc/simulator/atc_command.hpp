// ATC commands of the reference paper (Table 1) plus resume own navigation, and their effect.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "atc/icd/types.hpp"
#include "atc/simulator/flight_intent.hpp"
#include "atc/simulator/performance.hpp"

namespace atc::simulator {

/// The ICD's command kinds (the reference paper's Table 1 plus resume own navigation).
using CommandKind = icd::CommandKind;

/// One instruction, in SI: metres for levels and offsets, m/s of CAS for speeds.
struct AtcCommand {
  CommandKind kind = CommandKind::kNone;
  double change = 0.0;
};

std::string_view to_string(CommandKind kind);
/// Inverse of to_string ("climb", "speed_up", ...); nullopt for an unknown name.
std::optional<CommandKind> command_kind_from_string(std::string_view name);

/// The airspace band commands may lead into (PAPER_NOTES: 6000..12000 m).
struct LevelBand {
  double min_m = 6000.0;
  double max_m = 12000.0;
};

/// Applies `command` to `intent` for an aircraft in `state`: returns the new intent, or the
/// reason the command is refused (outside the type's envelope or the level band, no waypoint
/// to go direct to, a sign that disagrees with the kind).
struct CommandOutcome {
  std::optional<FlightIntent> intent;
  std::string refusal;  ///< empty when accepted
  bool accepted() const { return intent.has_value(); }
};
CommandOutcome apply_command(const AtcCommand& command, const FlightIntent& intent,
                             const AircraftState& state, const AircraftPerformance& perf,
                             LevelBand band = {});

/// The CAS the aircraft is targeting now (its cleared CAS or its schedule at this altitude).
double current_cas_target_mps(const FlightIntent& intent, const AircraftPerformance& perf,
                              double alt_m);

}  // namespace atc::simulator
