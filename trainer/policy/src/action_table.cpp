// The action table: Table 1 of the paper, other tables, and the feasibility mask.
#include "atc/policy/action_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "atc/simulator/units.hpp"

namespace atc::policy {

using simulator::AtcCommand;
using simulator::CommandKind;

namespace {
bool same(const AtcCommand& x, const AtcCommand& y) {
  return x.kind == y.kind && x.change == y.change;
}

// A controller's order of preference as a sortable key: (group, size, member, direction, index).
std::tuple<int, double, int, int, std::size_t> preference_key(const PolicyAction& a,
                                                              std::size_t index) {
  const int member = a.member == PairMember::kA ? 0 : 1;
  const double size = std::abs(a.command.change);
  switch (a.command.kind) {
    case CommandKind::kClimb:
      return {0, size, member, 0, index};
    case CommandKind::kDescend:
      return {0, size, member, 1, index};
    case CommandKind::kOffsetLeft:
      return {1, size, member, 0, index};
    case CommandKind::kOffsetRight:
      return {1, size, member, 1, index};
    case CommandKind::kDirectTo:
      return {2, 0.0, member, 0, index};
    case CommandKind::kSpeedUp:
      return {3, size, member, 0, index};
    case CommandKind::kSlowDown:
      return {3, size, member, 1, index};
    default:
      return {4, 0.0, 0, 0, index};
  }
}

}  // namespace

ActionTable::ActionTable(std::string name, std::vector<AtcCommand> per_aircraft)
    : name_(std::move(name)), per_aircraft_(std::move(per_aircraft)) {
  if (per_aircraft_.empty() || per_aircraft_.front().kind != CommandKind::kNone) {
    throw std::invalid_argument("action table '" + name_ + "': the first entry must be no command");
  }
  for (std::size_t i = 0; i < per_aircraft_.size(); ++i) {
    for (std::size_t j = i + 1; j < per_aircraft_.size(); ++j) {
      if (same(per_aircraft_[i], per_aircraft_[j])) {
        throw std::invalid_argument("action table '" + name_ + "': entries " + std::to_string(i) +
                                    " and " + std::to_string(j) + " are the same command");
      }
    }
  }
}

ActionTable ActionTable::paper() {
  std::vector<AtcCommand> commands{{CommandKind::kNone, 0.0}};
  for (int k = 1; k <= 5; ++k) commands.push_back({CommandKind::kClimb, 300.0 * k});
  for (int k = 1; k <= 5; ++k) commands.push_back({CommandKind::kDescend, -300.0 * k});
  for (int k = 1; k <= 3; ++k)
    commands.push_back({CommandKind::kSpeedUp, simulator::kt_to_mps(10.0 * k)});
  for (int k = 1; k <= 3; ++k) {
    commands.push_back({CommandKind::kSlowDown, -simulator::kt_to_mps(10.0 * k)});
  }
  commands.push_back({CommandKind::kDirectTo, 0.0});
  commands.push_back({CommandKind::kOffsetLeft, -simulator::nm_to_m(6.0)});
  commands.push_back({CommandKind::kOffsetRight, simulator::nm_to_m(6.0)});
  return ActionTable("paper-table1", std::move(commands));
}

PolicyAction ActionTable::action(std::size_t index) const {
  const std::size_t n = per_aircraft_.size();
  if (index >= 2 * n)
    throw std::out_of_range("action " + std::to_string(index) + " of " + std::to_string(2 * n));
  return {index < n ? PairMember::kA : PairMember::kB, per_aircraft_[index % n]};
}

std::size_t ActionTable::index_of(PairMember member, const AtcCommand& command) const {
  for (std::size_t i = 0; i < per_aircraft_.size(); ++i) {
    if (same(per_aircraft_[i], command))
      return (member == PairMember::kA ? 0 : per_aircraft_.size()) + i;
  }
  return size();
}

std::vector<bool> ActionTable::feasible(const simulator::TrafficAircraft& a,
                                        const simulator::TrafficAircraft& b,
                                        simulator::LevelBand band) const {
  std::vector<bool> mask(size(), false);
  const std::size_t n = per_aircraft_.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [offset, aircraft] : {std::pair{std::size_t{0}, &a}, std::pair{n, &b}}) {
      mask[offset + i] = simulator::apply_command(per_aircraft_[i], aircraft->intent,
                                                  aircraft->state, *aircraft->perf, band)
                             .accepted();
    }
  }
  return mask;
}

std::vector<std::size_t> ActionTable::controller_order() const {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < size(); ++i)
    if (action(i).command.kind != CommandKind::kNone) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return preference_key(action(x), x) < preference_key(action(y), y);
  });
  return order;
}

}  // namespace atc::policy
