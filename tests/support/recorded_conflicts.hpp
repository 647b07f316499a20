// A conflict publication written into a hand-made recording, as atc-record would have received
// it: the shadow evaluation's tests build their alerts from these.
#pragma once

#include <cstdint>
#include <string>

#include "atc/icd/types.hpp"
#include "atc/recording/recording_writer.hpp"

namespace atc::test {

/// Appends the conflict of a and b (times in s from t0_ns: detected, first loss, end of loss) in
/// `state`, received at_s + lag_ns; an ENDED one as a dispose.
inline void append_conflict(recording::RecordingWriter& w, std::int64_t t0_ns, std::int64_t lag_ns,
                            const std::string& a, const std::string& b, double detected_s,
                            double los_s, double los_end_s, icd::ConflictState state, double at_s) {
  const auto at = [t0_ns](double s) { return t0_ns + static_cast<std::int64_t>(s * 1e9); };
  icd::Conflict c;
  c.conflict_id = a + "~" + b;
  c.track_a = a;
  c.track_b = b;
  c.detected_time_ns = at(detected_s);
  c.los_time_ns = at(los_s);
  c.los_end_time_ns = at(los_end_s);
  c.state = state;
  w.append(c, at(at_s) + lag_ns, state == icd::ConflictState::kEnded);
}

}  // namespace atc::test
