// A daemon's stop: SIGINT and SIGTERM ask its loop to end.
#pragma once

#include <atomic>

namespace atc::common {

/// Installs handlers for SIGINT and SIGTERM (once, on the first call; call it before anything
/// starts threads) and returns the flag they set. The loop polls it and ends cleanly.
const std::atomic<bool>& stop_on_signals() noexcept;

}  // namespace atc::common
