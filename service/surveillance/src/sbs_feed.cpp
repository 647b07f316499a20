// An SBS-1 feed's lines into track samples.
#include "atc/surveillance/sbs_feed.hpp"

namespace atc::surveillance {

std::optional<icd::Track> SbsFeed::on_line(std::string_view line,
                                           std::optional<std::int64_t> received_ns) {
  ++counts_.lines;
  last_ = parse_sbs_line(line, message_);
  switch (last_.kind) {
    case SbsLineKind::kBlank:
      return std::nullopt;
    case SbsLineKind::kOther:
      ++counts_.other;
      return std::nullopt;
    case SbsLineKind::kDropped:
      counts_.drops.add(last_.drop);
      return std::nullopt;
    case SbsLineKind::kMessage:
      break;
  }
  ++counts_.messages;
  std::optional<std::int64_t> time_ns = received_ns;
  if (message_.time) {
    time_ns = clock_.utc_ns(*message_.time);
    if (!time_ns) {
      last_ = {SbsLineKind::kDropped, Drop::kBadTime, 8};
      counts_.drops.add(Drop::kBadTime);
      return std::nullopt;
    }
  }
  std::optional<icd::Track> sample = tracker_.on_message(message_, time_ns, counts_.drops);
  if (sample) ++counts_.samples;
  return sample;
}

}  // namespace atc::surveillance
