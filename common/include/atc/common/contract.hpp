// A broken precondition or invariant inside a library: a bug, not bad input (bad input gets an
// InputError). It is logged and the process aborts, so that the core dump shows where.
#pragma once

#include <string_view>

namespace atc::common {

/// Logs "<where>: <what>" at error level and aborts.
[[noreturn]] void contract_failure(std::string_view where, std::string_view what) noexcept;

}  // namespace atc::common
