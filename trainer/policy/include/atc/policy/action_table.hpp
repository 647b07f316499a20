// The action table of the policy: commands for aircraft A or B of the pair, or none (Table 1).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "atc/simulator/atc_command.hpp"
#include "atc/simulator/trajectory_predictor.hpp"

namespace atc::policy {

/// Which aircraft of the designated pair a command is for.
enum class PairMember { kA, kB };

/// One network output: a command (kNone for "no command") for aircraft A or B.
struct PolicyAction {
  PairMember member = PairMember::kA;
  simulator::AtcCommand command;
};

/// The commands each aircraft of the pair may be given, the same list for both: the network's
/// outputs are A's list, then B's. Data-driven: any list of commands can be configured.
class ActionTable {
 public:
  /// `per_aircraft` must start with the no-command entry and hold no duplicates.
  /// @throws std::invalid_argument otherwise.
  ActionTable(std::string name, std::vector<simulator::AtcCommand> per_aircraft);

  /// PAPER_NOTES, Actions: no command; climb and descend 300..1500 m in 300 m steps; speed +-10,
  /// 20, 30 kt of CAS; direct to the waypoint after the active one; 6 NM offsets left and right:
  /// 20 per aircraft, 40 outputs.
  static ActionTable paper();

  const std::string& name() const { return name_; }
  /// Number of network outputs (2 x the per-aircraft list).
  std::size_t size() const { return 2 * per_aircraft_.size(); }
  const std::vector<simulator::AtcCommand>& per_aircraft() const { return per_aircraft_; }
  /// The action of output `index` (< size()).
  PolicyAction action(std::size_t index) const;
  /// The output of a command for a member, or size() when the table does not hold it.
  std::size_t index_of(PairMember member, const simulator::AtcCommand& command) const;

  /// Which outputs may be taken now: an output is masked (false) when the simulator would refuse
  /// its command for that aircraft (outside its envelope, the level band or its ceiling; no
  /// waypoint to go direct to). No command is always feasible.
  std::vector<bool> feasible(const simulator::TrafficAircraft& a,
                             const simulator::TrafficAircraft& b,
                             simulator::LevelBand band = {}) const;

  /// The outputs with a command (no "no command"), in a controller's order of preference: level
  /// changes by size (300 m, then 600 m, ...; for each size climb A, descend A, climb B, descend
  /// B), then lateral offsets (A left, A right, B left, B right; smaller first), then direct-to
  /// (A, B), then speed changes by size (10 kt first; for each size faster A, slower A, faster B,
  /// slower B), then any other kind in table order.
  std::vector<std::size_t> controller_order() const;

 private:
  std::string name_;
  std::vector<simulator::AtcCommand> per_aircraft_;
};

}  // namespace atc::policy
