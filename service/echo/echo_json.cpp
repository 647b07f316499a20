// atc-echo's reading: ICD samples to JSON lines.
#include "echo_json.hpp"

#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "atc/dds/reader.hpp"
#include "atc/icd/json.hpp"

namespace atc::service::echo {
namespace {

template <class T>
std::uint64_t echo(const dds::Participant& participant, const EchoLimits& limits,
                   const std::atomic<bool>& stop, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  dds::Reader<T> reader(participant);
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(limits.duration_s));
  std::uint64_t printed = 0;
  while (!stop.load()) {
    if (limits.count != 0 && printed >= limits.count) {
      break;
    }
    auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(100));
    if (limits.duration_s > 0.0) {
      const auto now = Clock::now();
      if (now >= deadline) {
        break;
      }
      wait = std::min<std::chrono::nanoseconds>(wait, deadline - now);
    }
    const std::size_t room =
        limits.count == 0 ? 1024 : static_cast<std::size_t>(limits.count - printed);
    for (const dds::Received<T>& r : reader.take(wait, room)) {
      if (!r.meta.valid_data) {
        continue;
      }
      out << icd::to_json(r.data).dump() << '\n' << std::flush;
      ++printed;
    }
  }
  return printed;
}

}  // namespace

std::uint64_t run_echo(const dds::Participant& participant, dds::Topic topic,
                       const EchoLimits& limits, const std::atomic<bool>& stop, std::ostream& out) {
  return dds::visit_topic(topic,
                          [&]<class T>() { return echo<T>(participant, limits, stop, out); });
}

}  // namespace atc::service::echo
