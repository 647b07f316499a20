// A daemon's stop: SIGINT and SIGTERM ask its loop to end.
#include "atc/common/stop_signal.hpp"

#include <csignal>

namespace atc::common {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int /*signal*/) { g_stop.store(true); }

}  // namespace

const std::atomic<bool>& stop_on_signals() noexcept {
  static const bool installed = [] {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    return true;
  }();
  (void)installed;
  return g_stop;
}

}  // namespace atc::common
