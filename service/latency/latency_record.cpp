// atc-latency's bookkeeping: publish log, trigger matching, percentiles.
#include "latency_record.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "atc/common/quantile.hpp"

namespace atc::service::latency {

void PublishLog::add(const std::string& track_id, std::int64_t time_ns, std::int64_t sent_ns) {
  tracks_[track_id].emplace_back(time_ns, sent_ns);
  ++size_;
}

std::optional<std::int64_t> PublishLog::sent_ns(const std::string& track_id,
                                                std::int64_t time_ns) const {
  const auto t = tracks_.find(track_id);
  if (t == tracks_.end()) return std::nullopt;
  const auto& samples = t->second;
  const auto it = std::lower_bound(samples.begin(), samples.end(), time_ns,
                                   [](const auto& s, std::int64_t v) { return s.first < v; });
  if (it == samples.end() || it->first != time_ns) return std::nullopt;
  return it->second;
}

Percentiles percentiles_of(const std::vector<double>& values_us) {
  Percentiles p;
  p.count = values_us.size();
  if (values_us.empty()) return p;
  p.p50_us = *common::nearest_rank(values_us, 0.50);
  p.p99_us = *common::nearest_rank(values_us, 0.99);
  p.max_us = *common::nearest_rank(values_us, 1.0);
  return p;
}

LatencyFigures analyse(const PublishLog& log, const std::vector<ReceivedAdvisory>& heard,
                       std::int64_t measured_from_ns) {
  LatencyFigures f;
  std::vector<double> latency, republication, compute;
  std::set<std::tuple<std::string, std::string, std::int64_t>> seen;  // (advisory, trigger)
  for (const ReceivedAdvisory& a : heard) {
    if (a.ended) {
      ++f.ended;
      continue;
    }
    const std::optional<std::int64_t> sent =
        a.trigger_track_id.empty() ? std::nullopt
                                   : log.sent_ns(a.trigger_track_id, a.trigger_time_ns);
    if (!sent) {
      ++f.excluded;
      continue;
    }
    if (a.trigger_time_ns < measured_from_ns) {
      ++f.warmup;
      continue;
    }
    const double us = static_cast<double>(a.received_ns - *sent) / 1000.0;
    if (!seen.emplace(a.conflict_id, a.trigger_track_id, a.trigger_time_ns).second) {
      republication.push_back(us);
      continue;
    }
    latency.push_back(us);
    compute.push_back(a.compute_us);
    f.measured.push_back(
        {a.conflict_id, a.trigger_track_id, a.trigger_time_ns, *sent, a.received_ns, a.compute_us});
    if (a.first_verified) ++f.first_verified;
    if (a.any_verified && !a.first_verified) ++f.verified_not_first;
  }
  f.latency = percentiles_of(latency);
  f.republication = percentiles_of(republication);
  f.compute = percentiles_of(compute);
  return f;
}

}  // namespace atc::service::latency
