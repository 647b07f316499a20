// atc-gateway's configuration: the key tables (common/config_keys.hpp), read strictly, and the
// default file.
#include "gateway_config.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "atc/common/config_keys.hpp"
#include "atc/common/input_error.hpp"
#include "atc/dds/profiles.hpp"
#include "atc/icd/limits.hpp"
#include "atc/surveillance/asterix_uap.hpp"
#include "atc/surveillance/receiver_clock.hpp"

namespace atc::gateway {
namespace {

constexpr auto kAny = std::numeric_limits<std::size_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The categories whose edition a source may set: the category, its key, the key's comment.
struct EditionKey {
  std::uint8_t category;
  const char* key;
  const char* what;
};
constexpr std::array<EditionKey, 3> kEditionKeys{{
    {21, "cat021", "ASTERIX: the CAT021 edition (2.1 to 2.6)"},
    {48, "cat048", "ASTERIX: the CAT048 edition (1.27 to 1.31)"},
    {62, "cat062", "ASTERIX: the CAT062 edition (1.12, 1.17 to 1.19)"},
}};

// The gateway's own keys. `O` is GatewayOptions, or const GatewayOptions for the writer.
template <class V, class O>
void gateway_keys(V& v, O& o, std::int64_t& domain) {
  v.integer({"dds", "domain", "DDS domain id", "", "--domain and $ATC_DOMAIN override it"}, domain,
            0, 232);
  v.text({"dds", "profile",
          "Fast DDS participant profile (deploy/dds/NAME.xml; $ATC_DDS_PROFILES names their "
          "directory)",
          "", "--profile overrides it"},
         o.profile, kAny, false);
  v.text({"gateway", "instance", "its atm/health instance", "", "--instance overrides it"},
         o.instance, icd::kInstanceChars, false);
  v.number(
      {"gateway", "min_interval_s", "at most one published sample per aircraft per this interval",
       "data seconds", "0: every one; --min-interval overrides it"},
      o.min_interval_s, 0.0, 3600.0);
  v.number({"gateway", "fusion_window_s",
            "a source counts as reporting a Mode S address this long after its last report "
            "(the address's track is FUSED while more than one does, led by the most accurate)",
            "data seconds", "--fusion-window overrides it"},
           o.fusion_window_s, 0.1, 600.0);
  v.number({"gateway", "feed_timeout_s",
            "a live source silent this long makes the health degraded, naming it", "wall seconds",
            "--feed-timeout overrides it"},
           o.feed_timeout_s, 0.1, 3600.0);
  v.number({"gateway", "duplicate_window_s",
            "ASTERIX: a record received again within this, in one redundancy group, is a "
            "duplicate",
            "wall seconds"},
           o.duplicate_window_s, 0.0, 60.0);
  v.integer({"gateway", "wait_readers",
             "file sources start once this many readers of atm/tracks matched (at most 10 s)", "",
             "--wait-readers overrides it"},
            o.wait_readers, 0, 1000);
}

// The keys of one source, table "source[i]" (reading) or "source" (the default file's example).
template <class V, class S>
void source_keys(V& v, const std::string& t, std::string& uri, S& s,
                 std::array<std::string, 3>& editions) {
  v.text({t, "uri",
          "the source: sbs:FILE, sbs+tcp://HOST:PORT, pcap:FILE, asterix+udp://ADDR:PORT or "
          "opensky:FILE (docs/ICD.md, \"Surveillance sources\")"},
         uri, kAny, false);
  v.text({t, "timezone", "SBS-1: the receiver's time zone, an IANA name (Asia/Tokyo)"},
         s.sbs_timezone, kAny, false);
  v.number({t, "max_velocity_age_s",
            "SBS-1: a velocity may be this much older (or newer) than the position it goes out "
            "with",
            "seconds"},
           s.max_velocity_age_s, 0.001, 600.0);
  v.number({t, "alt_quantum_m",
            "the altitudes' reporting resolution (SBS-1, OpenSky, and ASTERIX records that do not "
            "say)",
            "metres", "7.62: 25 ft, as ADS-B reports"},
           s.alt_quantum_m, 0.0, 1000.0);
  v.text({t, "group",
          "ASTERIX: its redundancy group; sources of one group drop a record another member "
          "received within duplicate_window_s (dual LANs)",
          "", "\"\": a group of its own"},
         s.group, kAny, true);
  v.number(
      {t, "max_data_age_s", "ASTERIX: a report older than this when received is stale", "seconds"},
      s.max_data_age_s, 0.001, kInf);
  v.integer(
      {t, "pcap_port", "pcap sources: only the datagrams to this UDP port", "", "0: every one"},
      s.pcap_port, 0, 65535);
  v.text({t, "multicast_if",
          "asterix+udp sources: the IPv4 address of the interface a group is joined on"},
         s.multicast_interface, 15, false);
  for (std::size_t k = 0; k < kEditionKeys.size(); ++k) {
    v.text(
        {t + ".editions", kEditionKeys[k].key, kEditionKeys[k].what, "", "\"\": the newest known"},
        editions[k], 8, true);
  }
}

// The keys of one radar of a source, table "source[i].sensor[j]" or "source.sensor".
template <class V>
void sensor_keys(V& v, const std::string& t, std::int64_t& sac, std::int64_t& sic,
                 surveillance::SensorPosition& p) {
  v.integer({t, "sac", "the radar's SAC (its CAT048 plots' I048/010)"}, sac, 0, 255);
  v.integer({t, "sic", "the radar's SIC"}, sic, 0, 255);
  v.number({t, "lat_deg", "its latitude, WGS-84", "degrees"}, p.lat_deg, -90.0, 90.0);
  v.number({t, "lon_deg", "its longitude, WGS-84", "degrees"}, p.lon_deg, -180.0, 180.0);
  v.number({t, "height_m", "its height above mean sea level", "metres"}, p.height_m, -1000.0,
           10000.0);
}

// The keys of one SDPS of a source, table "source[i].system[j]" or "source.system".
template <class V>
void system_keys(V& v, const std::string& t, std::int64_t& sac, std::int64_t& sic,
                 surveillance::SystemReference& p) {
  v.integer({t, "sac", "the SDPS's SAC (its CAT062 tracks' I062/010)"}, sac, 0, 255);
  v.integer({t, "sic", "the SDPS's SIC"}, sic, 0, 255);
  v.number({t, "lat_deg",
            "its system reference point's latitude, WGS-84: the origin of the oblique "
            "stereographic plane (EPSG 9809) of its I062/100 positions",
            "degrees"},
           p.lat_deg, -90.0, 90.0);
  v.number({t, "lon_deg", "the reference point's longitude, WGS-84", "degrees"}, p.lon_deg, -180.0,
           180.0);
}

// The tables "T.NAME[j]" of a source, each read by `keys` (which reads its sac and sic, both
// required), by SAC * 256 + SIC.
template <class P, class Keys>
std::map<std::uint16_t, P> read_by_sac_sic(common::TomlReader& r, const std::string& t,
                                           const std::string& name, Keys keys) {
  std::map<std::uint16_t, P> out;
  const std::size_t tables = r.table_count(t + "." + name);
  for (std::size_t j = 0; j < tables; ++j) {
    const std::string st = t + "." + name + "[" + std::to_string(j) + "]";
    std::int64_t sac = -1, sic = -1;
    P p;
    keys(r, st, sac, sic, p);
    if (sac < 0 || sic < 0) throw r.rule_error({st}, st + ": sac and sic are required");
    out[static_cast<std::uint16_t>(sac * 256 + sic)] = p;
  }
  return out;
}

// One [[source]] table read: its URI parsed, editions and time zone checked.
SourceSpec read_source(common::TomlReader& r, std::size_t i) {
  const std::string t = "source[" + std::to_string(i) + "]";
  std::string uri;
  SourceSettings s;
  std::array<std::string, 3> editions;
  source_keys(r, t, uri, s, editions);
  if (uri.empty()) throw r.rule_error({t}, t + ": uri is required");
  SourceSpec spec;
  try {
    spec = parse_source(uri);
  } catch (const common::UsageError& e) {
    throw r.rule_error({t + ".uri"}, t + ".uri: " + e.what());
  }
  try {
    (void)surveillance::ReceiverClock(s.sbs_timezone);
  } catch (const common::InputError& e) {
    throw r.rule_error({t + ".timezone"}, t + ".timezone: " + e.what());
  }
  for (std::size_t k = 0; k < kEditionKeys.size(); ++k) {
    if (editions[k].empty()) continue;
    const std::uint8_t category = kEditionKeys[k].category;
    const std::string key = t + ".editions." + kEditionKeys[k].key;
    if (!surveillance::asterix::find_edition(category, editions[k])) {
      std::string known;
      for (const std::string& e : surveillance::asterix::known_editions(category))
        known += (known.empty() ? "" : ", ") + e;
      throw r.rule_error(
          {key}, key + ": \"" + editions[k] + "\" is not a known edition (known: " + known + ")");
    }
    s.editions[category] = editions[k];
  }
  s.sensors = read_by_sac_sic<surveillance::SensorPosition>(r, t, "sensor",
                                                            &sensor_keys<common::TomlReader>);
  s.systems = read_by_sac_sic<surveillance::SystemReference>(
      r, t, "system",
      [](common::TomlReader& v, const std::string& st, std::int64_t& sac, std::int64_t& sic,
         surveillance::SystemReference& p) {
        system_keys(v, st, sac, sic, p);
        if (std::abs(p.lat_deg) == 90.0)
          throw v.rule_error({st + ".lat_deg"},
                             st + ".lat_deg: a pole has no stereographic plane of its own");
      });
  spec.settings = std::move(s);
  return spec;
}

}  // namespace

GatewayConfig read_gateway_config(const std::string& path) {
  common::TomlReader r(common::read_config_file(path), path);
  GatewayConfig c;
  c.options.profile = dds::kDefaultProfile;
  std::int64_t domain = -1;
  gateway_keys(r, c.options, domain);
  if (domain >= 0) c.domain = domain;
  const std::size_t sources = r.table_count("source");
  for (std::size_t i = 0; i < sources; ++i) c.options.sources.push_back(read_source(r, i));
  r.finish();
  return c;
}

std::string default_gateway_config() {
  common::DefaultFileWriter w(
      "atc-gateway's configuration: every key with its built-in default, written by atc-gateway "
      "--default-config (a test checks that deploy/config/gateway.toml is what it writes). Read "
      "with --config PATH; the command line's options override the keys they name. Sources are "
      "[[source]] tables, each with its own settings (a source named on the command line takes "
      "the command line's). Unknown tables or keys, wrong types and values out of range are "
      "errors naming file, line, key.");
  GatewayOptions defaults;
  defaults.profile = dds::kDefaultProfile;
  std::int64_t domain = 0;
  gateway_keys(w, defaults, domain);
  w.begin_example("source",
                  "A source (repeat the table for each): the gateway reads every one at once. "
                  "Only uri is required; the other keys default as shown. For example:");
  std::string uri = "asterix+udp://239.1.1.1:8600";
  SourceSettings example;
  std::array<std::string, 3> editions{"", "", "1.18"};
  source_keys(w, "source", uri, example, editions);
  w.begin_example("source.sensor",
                  "A radar of the source's CAT048 plots (repeat for each; sac and sic required):");
  std::int64_t sac = 25, sic = 12;
  surveillance::SensorPosition radar{45.743, 16.069, 120.0};
  sensor_keys(w, "source.sensor", sac, sic, radar);
  w.begin_example("source.system",
                  "An SDPS of the source's CAT062 tracks (repeat for each; sac and sic required), "
                  "to place a track that gives only its Cartesian position (I062/100):");
  sac = 25;
  sic = 4;
  surveillance::SystemReference reference{47.5, 14.0};
  system_keys(w, "source.system", sac, sic, reference);
  return w.text();
}

}  // namespace atc::gateway
