// atc-echo's DDS edge: reads one ICD topic and prints each sample as one JSON line.
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>

#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"

namespace atc::service::echo {

/// When to stop reading.
struct EchoLimits {
  std::uint64_t count = 0;  ///< stop after this many samples; 0 = no limit
  double duration_s = 0.0;  ///< stop after this many wall seconds; 0 = no limit
};

/// Reads `topic` with its ICD QoS and writes one JSON object per valid sample to `out` (field
/// names as in atm.idl, enums by their IDL names, 64-bit integers as JSON integers), flushing
/// each line. Instance state changes without data are not printed. Returns when a limit is
/// reached or `stop` becomes true (checked at least every 100 ms). Returns the samples printed.
/// Throws DdsError when the reader cannot be created.
std::uint64_t run_echo(const dds::Participant& participant, dds::Topic topic,
                       const EchoLimits& limits, const std::atomic<bool>& stop, std::ostream& out);

}  // namespace atc::service::echo
