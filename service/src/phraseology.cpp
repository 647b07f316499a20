// Instructions as a controller says them (ICAO Doc 4444 phrases, metric or feet levels).
#include "atc/service/phraseology.hpp"

#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::service {

using simulator::AtcCommand;
using simulator::CommandKind;

namespace {

constexpr double kMetricLevelStep_m = 300.0;
constexpr double kFeetLevelStep_ft = 1000.0;

std::string whole(double v) { return std::to_string(std::lround(v)); }

std::string level(double alt_m, LevelSystem system) {
  if (system == LevelSystem::kMetric) return whole(alt_m) + " m";
  const long fl = std::lround(simulator::m_to_ft(alt_m) / 100.0);
  return "FL" + std::string(fl < 100 ? "0" : "") + std::to_string(fl);
}

}  // namespace

AtcCommand flown_command(const AtcCommand& trained, LevelSystem system) {
  const bool level_change =
      trained.kind == CommandKind::kClimb || trained.kind == CommandKind::kDescend;
  if (system == LevelSystem::kMetric || !level_change) return trained;
  const double levels = trained.change / kMetricLevelStep_m;
  return AtcCommand{trained.kind, simulator::ft_to_m(levels * kFeetLevelStep_ft)};
}

std::string instruction_text(std::string_view callsign, const AtcCommand& command, double target,
                             std::string_view waypoint, LevelSystem system) {
  std::string text(callsign);
  switch (command.kind) {
    case CommandKind::kClimb:
      return text + " climb to " + level(target, system);
    case CommandKind::kDescend:
      return text + " descend to " + level(target, system);
    case CommandKind::kSpeedUp:
      return text + " increase speed by " + whole(simulator::mps_to_kt(command.change)) + " knots";
    case CommandKind::kSlowDown:
      return text + " reduce speed by " + whole(simulator::mps_to_kt(-command.change)) + " knots";
    case CommandKind::kDirectTo:
      return text + " proceed direct " + std::string(waypoint);
    case CommandKind::kOffsetLeft:
      return text + " offset " + whole(simulator::m_to_nm(-command.change)) +
             " miles left of route";
    case CommandKind::kOffsetRight:
      return text + " offset " + whole(simulator::m_to_nm(command.change)) +
             " miles right of route";
    case CommandKind::kResume:
      return text + " resume own navigation";
    case CommandKind::kNone:
      break;
  }
  return text + " no instruction";
}

}  // namespace atc::service
