// A set of scenarios with where it came from, so that a model can say what it was trained on and
// an evaluation can refuse to test on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "atc/common/input_error.hpp"
#include "atc/simulator/scenario.hpp"

namespace atc::trainer {

/// A scenario source that cannot be used (unreadable file, bad line, empty set): the message
/// names the file, line and key.
class ScenarioPoolError : public common::InputError {
 public:
  using common::InputError::InputError;
};

/// The scenarios and their provenance. The model header's "pool" object is
///   {"source": "generate", "seed": S, "count": N, "digest": D} or
///   {"source": "file", "file": NAME, "count": N, "digest": D, "ids": [...]}
/// with D the SHA-256 (hex) of the scenarios' ids and contents (their scenario-file lines).
struct ScenarioPool {
  std::string source;                 ///< "generate" or "file"
  std::optional<std::uint64_t> seed;  ///< generate
  bool plausible = false;             ///< generate: with --plausible ("plausible": true)
  std::string file;                   ///< file (its name as given)
  std::vector<simulator::Scenario> scenarios;
  std::string digest;
};

/// Scenarios 0..n-1 of `atc-sim scenarios --generate n --seed seed` (the same scenarios; with
/// `plausible`, those of --plausible); progress in the log (info) for large sets.
ScenarioPool generate_pool(std::size_t n, std::uint64_t seed, bool plausible = false);
/// A scenario file (ICD); ScenarioPoolError on any bad line, or if it holds no scenario.
ScenarioPool read_pool(const std::string& path);

/// SHA-256 (hex) over each scenario's id and scenario-file line, in order.
std::string pool_digest(const std::vector<simulator::Scenario>& scenarios);

/// The header's description of a pool (above).
nlohmann::json describe(const ScenarioPool& pool);

/// Which of `candidates` a described pool holds: a generated pool by its seed and count (ids
/// g<seed>_<i>, i < count), a file pool by its ids. Returns the ids found.
std::vector<std::string> overlap(const nlohmann::json& pool_description,
                                 const std::vector<simulator::Scenario>& candidates);

}  // namespace atc::trainer
