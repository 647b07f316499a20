// Domain id precedence and validation.
#include "atc/common/domain.hpp"

#include <charconv>
#include <cstdlib>
#include <string>

#include "atc/common/input_error.hpp"

namespace atc::common {
namespace {

int checked(std::int64_t value, const char* source) {
  if (value < 0 || value > kMaxDomainId) {
    throw ConfigError(std::string("DDS domain id ") + std::to_string(value) + " from " + source +
                      " is outside 0.." + std::to_string(kMaxDomainId));
  }
  return static_cast<int>(value);
}

}  // namespace

int resolve_domain(const DomainSources& sources) {
  if (sources.flag) {
    return checked(*sources.flag, "--domain");
  }
  if (sources.environment) {
    const std::string& text = *sources.environment;
    std::int64_t value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end) {
      throw ConfigError("ATC_DOMAIN='" + text + "' is not an integer domain id (0.." +
                        std::to_string(kMaxDomainId) + ")");
    }
    return checked(value, "ATC_DOMAIN");
  }
  if (sources.config) {
    return checked(*sources.config, "the configuration");
  }
  return 0;
}

int resolve_domain(std::optional<std::int64_t> flag, std::optional<std::int64_t> config) {
  DomainSources sources{.flag = flag, .environment = std::nullopt, .config = config};
  if (const char* env = std::getenv("ATC_DOMAIN")) {  // NOLINT(concurrency-mt-unsafe)
    sources.environment = std::string(env);
  }
  return resolve_domain(sources);
}

}  // namespace atc::common
