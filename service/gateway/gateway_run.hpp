// atc-gateway's run: each source on a thread of its own, its lines or datagrams into track
// samples, at most one per track per interval published on atm/tracks (and the instances a
// track leaves ended); its own atm/health once a second; a summary at the end.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gateway_source.hpp"

namespace atc::gateway {

struct GatewayOptions {
  std::vector<SourceSpec> sources;  ///< each with its settings
  int domain = 0;
  std::string profile;
  double rate = 1.0;  ///< file sources: data seconds per wall second
  bool fast = false;  ///< file sources: no pacing
  double min_interval_s = 1.0;
  double fusion_window_s = 5.0;  ///< a source counts as reporting a track this long (data s)
  std::size_t wait_readers = 0;  ///< file sources wait (up to 10 s) for this many track readers
  std::string instance = "atc-gateway";  ///< its atm/health instance
  double feed_timeout_s = 10.0;          ///< a live source silent this long degrades the health
  double duplicate_window_s = 2.0;       ///< a record again within this is a duplicate
  std::optional<std::int64_t> date_ns;   ///< asterix+udp: the day (midnight, UTC ns) times join
  /// File sources: a sample goes only when these atm/health instances have done their work on
  /// what came before (docs/ICD.md, "Pacing"); with fast, as fast as they allow.
  std::vector<std::string> paced_by;
  double pace_margin_s = 0.5;  ///< data seconds a sample may be ahead (below min_interval_s)
};

/// Runs until every file source has ended (and then returns), or, with a live source, until
/// `stop`. The summary is one JSON object (docs/ICD.md, atc-gateway --json).
std::string run_gateway(const GatewayOptions& options, const std::atomic<bool>& stop);

}  // namespace atc::gateway
