// DDS domain id selection, the same in every DDS program: --domain, then ATC_DOMAIN, then the
// configuration, then 0. No DDS here (the service's configuration chooses a domain too).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace atc::common {

/// Highest domain id we accept (Fast DDS's UDP port formula leaves room for 232).
inline constexpr std::int64_t kMaxDomainId = 232;

/// Where a domain id may come from, highest precedence first.
struct DomainSources {
  std::optional<std::int64_t> flag;        ///< the --domain value
  std::optional<std::string> environment;  ///< the text of ATC_DOMAIN
  std::optional<std::int64_t> config;      ///< the configuration file's value
};

/// The first of flag, environment, config that is set, else 0.
/// Throws ConfigError naming the source when the chosen value is not an integer in 0..232.
int resolve_domain(const DomainSources& sources);

/// resolve_domain() with the environment read from ATC_DOMAIN. Throws ConfigError.
/// Thread safe as long as nothing modifies the environment concurrently.
int resolve_domain(std::optional<std::int64_t> flag, std::optional<std::int64_t> config = {});

}  // namespace atc::common
