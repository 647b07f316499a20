// Instructions as a controller says them, in the deployment's level system (DESIGN.md).
#pragma once

#include <string>
#include <string_view>

#include "atc/simulator/atc_command.hpp"

namespace atc::service {

/// How levels are counted where the service runs: `metric` (China's 300 m levels, metres in the
/// phraseology; what the network is trained on) or `feet` (1000 ft levels, flight levels in the
/// phraseology).
enum class LevelSystem { kMetric, kFeet };

/// The command an aircraft flies for a command of the network's table: unchanged in metric; in
/// feet, each 300 m of a level change becomes 1000 ft (300 m -> 1000 ft, 600 m -> 2000 ft, ...).
/// Other kinds are the same in both systems.
simulator::AtcCommand flown_command(const simulator::AtcCommand& trained, LevelSystem system);

/// The instruction for `callsign`: `target` is the level the aircraft is cleared to (m) for a
/// climb or descent, its new CAS (m/s) for a speed change, unused otherwise; `waypoint` the fix
/// of a direct-to. For example "CCA1234 climb to 9800 m", "CCA1234 climb to FL340",
/// "CES5678 reduce speed by 10 knots", "CSN123 proceed direct PIKAS",
/// "CHH88 offset 6 miles right of route", "CCA1234 resume own navigation".
std::string instruction_text(std::string_view callsign, const simulator::AtcCommand& command,
                             double target, std::string_view waypoint, LevelSystem system);

}  // namespace atc::service
