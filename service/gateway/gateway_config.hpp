// atc-gateway's configuration file (deploy/config/gateway.toml, docs/ICD.md "atc-gateway
// --config"): the DDS domain and profile, the gateway's own settings, and its sources, each
// with its own settings ([[source]] tables).
#pragma once

#include <optional>
#include <string>

#include "gateway_run.hpp"

namespace atc::gateway {

/// What a configuration file sets: the options (sources with their settings included), and the
/// domain it names, which --domain and $ATC_DOMAIN override.
struct GatewayConfig {
  GatewayOptions options;
  std::optional<std::int64_t> domain;
};

/// Reads `path` strictly: unknown tables or keys, wrong types, values out of range, a source,
/// edition or time zone that cannot be used are common::ConfigError naming the file, the line
/// and the key.
GatewayConfig read_gateway_config(const std::string& path);

/// The commented default file (deploy/config/gateway.toml is this text, a test checks): every
/// key with its default, and a [[source]] table as a commented example.
std::string default_gateway_config();

}  // namespace atc::gateway
