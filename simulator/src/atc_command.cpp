// Applying ATC commands to an aircraft's intent, refusing those outside its envelope.
#include "atc/simulator/atc_command.hpp"

#include <cmath>
#include <cstdio>

#include "atc/simulator/guidance.hpp"
#include "atc/simulator/isa.hpp"
#include "atc/simulator/units.hpp"

namespace atc::simulator {
namespace {

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[160];
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  std::snprintf(buf, sizeof buf, fmt, args...);
#pragma GCC diagnostic pop
  return buf;
}

CommandOutcome refuse(std::string reason) { return {std::nullopt, std::move(reason)}; }

// The sign a kind's change must have: + climb, faster, right; - descend, slower, left.
std::optional<bool> positive_change(CommandKind kind) {
  switch (kind) {
    case CommandKind::kClimb:
    case CommandKind::kSpeedUp:
    case CommandKind::kOffsetRight:
      return true;
    case CommandKind::kDescend:
    case CommandKind::kSlowDown:
    case CommandKind::kOffsetLeft:
      return false;
    default:
      return std::nullopt;
  }
}

}  // namespace

std::string_view to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::kNone:
      return "none";
    case CommandKind::kClimb:
      return "climb";
    case CommandKind::kDescend:
      return "descend";
    case CommandKind::kSpeedUp:
      return "speed_up";
    case CommandKind::kSlowDown:
      return "slow_down";
    case CommandKind::kDirectTo:
      return "direct_to";
    case CommandKind::kOffsetLeft:
      return "offset_left";
    case CommandKind::kOffsetRight:
      return "offset_right";
    case CommandKind::kResume:
      return "resume";
  }
  return "none";
}

std::optional<CommandKind> command_kind_from_string(std::string_view name) {
  for (const CommandKind k :
       {CommandKind::kNone, CommandKind::kClimb, CommandKind::kDescend, CommandKind::kSpeedUp,
        CommandKind::kSlowDown, CommandKind::kDirectTo, CommandKind::kOffsetLeft,
        CommandKind::kOffsetRight, CommandKind::kResume}) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

double current_cas_target_mps(const FlightIntent& intent, const AircraftPerformance& perf,
                              double alt_m) {
  if (intent.cleared_cas_mps > 0.0) return intent.cleared_cas_mps;
  return tas_to_cas(target_tas_mps(intent, perf, alt_m), alt_m);
}

CommandOutcome apply_command(const AtcCommand& command, const FlightIntent& intent,
                             const AircraftState& state, const AircraftPerformance& perf,
                             LevelBand band) {
  FlightIntent next = intent;
  const double change = command.change;
  if (const std::optional<bool> positive = positive_change(command.kind);
      positive && (change == 0.0 || (change > 0.0) != *positive)) {
    return refuse(std::string(to_string(command.kind)) + " needs a " +
                  (*positive ? "positive" : "negative") + " change, got " + format("%g", change));
  }
  switch (command.kind) {
    case CommandKind::kNone:
      return {next, {}};
    case CommandKind::kClimb:
    case CommandKind::kDescend: {
      const double target = intent.cleared_alt_m + change;
      if (target > perf.ceiling_m) {
        return refuse(
            format("%.0f m is above the type's ceiling of %.0f m", target, perf.ceiling_m));
      }
      if (target < band.min_m || target > band.max_m) {
        return refuse(format("%.0f m is outside the level band %.0f m", target, band.min_m) +
                      format("..%.0f m", band.max_m));
      }
      next.cleared_alt_m = target;
      // A new level with the cleared CAS must stay below M_MO there.
      if (next.cleared_cas_mps > 0.0 && cas_to_mach(next.cleared_cas_mps, target) > perf.m_mo) {
        return refuse(format("the cleared CAS exceeds M_MO %.2f at %.0f m", perf.m_mo, target));
      }
      return {next, {}};
    }
    case CommandKind::kSpeedUp:
    case CommandKind::kSlowDown: {
      const double cas = current_cas_target_mps(intent, perf, state.alt_m) + change;
      if (cas < perf.v_min_cas_mps) {
        return refuse(format("CAS %.0f kt is below the type's minimum clean speed %.0f kt",
                             mps_to_kt(cas), mps_to_kt(perf.v_min_cas_mps)));
      }
      if (cas > perf.v_mo_cas_mps) {
        return refuse(format("CAS %.0f kt is above the type's V_MO %.0f kt", mps_to_kt(cas),
                             mps_to_kt(perf.v_mo_cas_mps)));
      }
      const double highest = std::max(state.alt_m, intent.cleared_alt_m);
      if (cas_to_mach(cas, highest) > perf.m_mo) {
        return refuse(format("CAS %.0f kt is above the type's M_MO %.2f at this level",
                             mps_to_kt(cas), perf.m_mo));
      }
      next.cleared_cas_mps = cas;
      return {next, {}};
    }
    case CommandKind::kDirectTo:
      if (intent.active_waypoint + 1 >= intent.route.size()) {
        return refuse("no waypoint after the active one to fly direct to");
      }
      next.active_waypoint = intent.active_waypoint + 1;
      next.direct_from = state.position;
      return {next, {}};
    case CommandKind::kOffsetLeft:
    case CommandKind::kOffsetRight: {
      if (std::abs(change) > nm_to_m(20.0)) {
        return refuse(format("an offset of %.1f NM is more than 20 NM", m_to_nm(std::abs(change))));
      }
      next.offset_m = change;
      return {next, {}};
    }
    case CommandKind::kResume:
      next.offset_m = 0.0;
      next.direct_from.reset();
      next.cleared_alt_m = intent.filed_alt_m;
      next.cleared_cas_mps = 0.0;
      return {next, {}};
  }
  return refuse("unknown command");
}

}  // namespace atc::simulator
