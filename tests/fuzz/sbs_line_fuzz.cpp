// libFuzzer target: any bytes as an SBS-1 feed, line by line through the decoder, the receiver's
// clock (Asia/Tokyo, with its day boundary) and the tracker. A crash, a sanitizer report or a
// track sample outside the ICD's limits is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "atc/icd/limits.hpp"
#include "atc/surveillance/receiver_clock.hpp"
#include "atc/surveillance/sbs_message.hpp"
#include "atc/surveillance/sbs_tracker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atc::surveillance;
  static ReceiverClock clock("Asia/Tokyo");
  SbsTracker tracker;
  DropCounts drops;
  SbsMessage m;
  std::string_view feed(reinterpret_cast<const char*>(data), size);
  while (!feed.empty()) {
    const std::size_t end = feed.find('\n');
    const std::string_view line = feed.substr(0, end);
    feed.remove_prefix(end == std::string_view::npos ? feed.size() : end + 1);
    if (parse_sbs_line(line, m).kind != SbsLineKind::kMessage) continue;
    std::optional<std::int64_t> t;
    if (m.time) t = clock.utc_ns(*m.time);
    if (const std::optional<atc::icd::Track> s = tracker.on_message(m, t, drops)) {
      const bool plausible =
          s->lat_deg >= atc::icd::kMinLatDeg && s->lat_deg <= atc::icd::kMaxLatDeg &&
          s->lon_deg >= atc::icd::kMinLonDeg && s->lon_deg <= atc::icd::kMaxLonDeg &&
          s->alt_m >= atc::icd::kMinAltM && s->alt_m <= atc::icd::kMaxAltM && s->gs_mps >= 0.0 &&
          s->gs_mps <= atc::icd::kMaxGsMps && s->track_deg >= 0.0 && s->track_deg < 360.0 &&
          !s->track_id.empty();
      if (!plausible) std::abort();
    }
  }
  return 0;
}
