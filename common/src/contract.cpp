// A broken contract: logged, then abort.
#include "atc/common/contract.hpp"

#include <cstdlib>

#include "atc/common/log.hpp"

namespace atc::common {

void contract_failure(std::string_view where, std::string_view what) noexcept {
  write_log(LogLevel::kError, fmt::format("{}: {}", where, what));  // a throw terminates too
  std::abort();
}

}  // namespace atc::common
