// The advice each conflict got, from the advisories and clearances heard.
#include "advice_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace atc::service::loop {

bool same_instruction(const FirstResolution& a, const FirstResolution& b) {
  // No further instruction, whichever pair member it names: nothing to clear in either.
  if (a.command.kind == simulator::CommandKind::kNone &&
      b.command.kind == simulator::CommandKind::kNone)
    return true;
  return a.track_id == b.track_id && a.command.kind == b.command.kind &&
         std::abs(a.command.change - b.command.change) <= 1e-3;
}

std::vector<ConflictAdvice> summarize_advice(const std::vector<AdvisoryHeard>& advisories,
                                             const std::vector<ClearanceHeard>& clearances) {
  std::map<std::string, double> first_cleared_t_s;
  std::map<std::string, std::size_t> cleared;
  for (const ClearanceHeard& c : clearances) {
    ++cleared[c.conflict_id];
    const auto known = first_cleared_t_s.find(c.conflict_id);
    if (known == first_cleared_t_s.end() || c.issued_t_s < known->second)
      first_cleared_t_s[c.conflict_id] = c.issued_t_s;
  }
  struct State {
    ConflictAdvice advice;
    std::optional<FirstResolution> verified_first;  ///< the verified first resolution standing
    bool ended = false;
  };
  std::map<std::string, double> ended_t_s;
  for (const AdvisoryHeard& a : advisories)
    if (a.ended) ended_t_s.try_emplace(a.conflict_id, std::max(a.t_s, a.heard_t_s));
  std::vector<State> states;
  std::map<std::string, std::size_t> index;
  // The last verified first resolution each conflict advised (kept after its end).
  std::map<std::string, FirstResolution> last_verified;
  const auto advised_elsewhere = [&last_verified](const std::string& id, const FirstResolution& r) {
    return std::any_of(last_verified.begin(), last_verified.end(), [&](const auto& other) {
      return other.first != id && same_instruction(other.second, r);
    });
  };
  for (const AdvisoryHeard& a : advisories) {
    // A conflict is advised here from its first resolution advisory on: the end (or the resume)
    // of one advised before the scenario began is not its advice.
    if (index.count(a.conflict_id) == 0 && (a.ended || a.resume)) continue;
    auto [at, added] = index.try_emplace(a.conflict_id, states.size());
    if (added) {
      State s;
      s.advice.conflict_id = a.conflict_id;
      s.advice.first_advisory_t_s = a.t_s;
      s.advice.clearances = cleared[a.conflict_id];
      states.push_back(s);
    }
    State& s = states[at->second];
    if (a.ended) s.ended = true;
    if (s.ended || a.resume) continue;
    constexpr double kNever = std::numeric_limits<double>::infinity();
    const auto c = first_cleared_t_s.find(a.conflict_id);
    const auto e = ended_t_s.find(a.conflict_id);
    const double changed_t_s = std::min(c != first_cleared_t_s.end() ? c->second : kNever,
                                        e != ended_t_s.end() ? e->second : kNever);
    const bool verified = a.first && a.first->verified;
    const bool taken_over = verified && s.verified_first &&
                            s.verified_first->command.kind == simulator::CommandKind::kNone &&
                            advised_elsewhere(a.conflict_id, *a.first);
    if (s.verified_first && a.t_s < changed_t_s - kProgramsSkewS && !taken_over &&
        (!verified || !same_instruction(*a.first, *s.verified_first)))
      ++s.advice.withdrawn_verified;
    s.verified_first = verified ? a.first : std::nullopt;
    if (verified) last_verified[a.conflict_id] = *a.first;
    if (verified && !s.advice.first_verified_t_s) {
      s.advice.first_verified_t_s = a.t_s;
      s.advice.verified_lead_s = a.los_t_s - a.t_s;
    }
  }
  std::vector<ConflictAdvice> out;
  out.reserve(states.size());
  for (State& s : states) out.push_back(std::move(s.advice));
  return out;
}

}  // namespace atc::service::loop
