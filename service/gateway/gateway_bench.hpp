// atc-gateway bench: decoding measured on one core (docs/ICD.md, atc-gateway bench --json).
#pragma once

#include <string>

namespace atc::gateway {

/// Runs the decoding benchmarks `repeats` times each and gives the medians as one JSON object:
/// `sbs_lines_per_s` (SBS-1 lines decoded, timed in a zone and gathered into samples).
std::string run_bench(int repeats);

}  // namespace atc::gateway
