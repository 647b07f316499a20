// Synthetic airways: hubs, links chained into airways, legs, parallel tracks, crossing fixes.
#include "atc/simulator/airway_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

namespace atc::simulator {
namespace {

/// Nearest hubs examined as link candidates of each hub.
constexpr std::size_t kLinkCandidates = 8;
/// Longest airway, in hub-to-hub links.
constexpr std::size_t kMaxLinksPerAirway = 10;
/// Most links in a row that an airway shares with another.
constexpr std::size_t kMaxSharedLinks = 3;
/// Hub k blocks the link i-j if d_ik^2 + d_jk^2 < kLinkBlockFactor * d_ij^2: 1 is the Gabriel
/// graph; below 1 a few more links survive, some of them at narrower angles (as in real networks).
constexpr double kLinkBlockFactor = 0.8;
/// A crossing this close to an existing fix of the crossing legs reuses that fix, m.
constexpr double kSnapToFix_m = 2.0e3;
/// Lateral scatter of intermediate fixes about the straight link, m (1 sigma).
constexpr double kLateralScatter_m = 1.5e3;

/// Equirectangular distance, m: good to ~1 % over a few hundred km, used for spacing only.
double approx_distance_m(LatLon a, LatLon b) {
  const double mean_lat = deg_to_rad(0.5 * (a.lat_deg + b.lat_deg));
  const double dx = deg_to_rad(wrap_180(b.lon_deg - a.lon_deg)) * std::cos(mean_lat);
  const double dy = deg_to_rad(b.lat_deg - a.lat_deg);
  return kMeanEarthRadius * std::hypot(dx, dy);
}

/// Makes unique fix names and airway designators that look like real ones.
class Namer {
 public:
  explicit Namer(Rng& rng) : rng_(rng) {}

  /// Five letters, consonant-vowel patterns such as "BEMKI", "KARTA", "HALON".
  std::string fix_name() {
    static constexpr std::array<const char*, 3> kPatterns{"CVCVC", "CVCCV", "VCVCV"};
    static constexpr std::string_view kConsonants = "BDFGHJKLMNPRSTVWXZ";
    static constexpr std::string_view kVowels = "AEIOU";
    for (;;) {
      const char* pattern = kPatterns[pick(kPatterns.size())];
      std::string name;
      for (const char* c = pattern; *c != '\0'; ++c) {
        const std::string_view set = *c == 'C' ? kConsonants : kVowels;
        name.push_back(set[pick(set.size())]);
      }
      if (fix_names_.insert(name).second) return name;
    }
  }

  /// A letter and a number, such as "A461", "W45".
  std::string designator() {
    static constexpr std::string_view kLetters = "ABGHJRVWY";
    for (;;) {
      std::string d(1, kLetters[pick(kLetters.size())]);
      // Three digits as in China; four once the three-digit names run short (huge regions).
      d += std::to_string(uniform_int(rng_, 1, designators_.size() < 4000 ? 999 : 9999));
      if (designators_.insert(d).second) return d;
    }
  }

 private:
  std::size_t pick(std::size_t n) {
    return static_cast<std::size_t>(uniform_int(rng_, 0, static_cast<std::int64_t>(n) - 1));
  }

  Rng& rng_;
  std::unordered_set<std::string> fix_names_;
  std::unordered_set<std::string> designators_;
};

/// Hubs spread over the region by dart throwing with a minimum spacing.
std::vector<LatLon> place_hubs(const AirwayGeneratorConfig& c, Rng& rng) {
  const Region& r = c.region;
  const double mid_lat = deg_to_rad(0.5 * (r.lat_min_deg + r.lat_max_deg));
  const double area_m2 = kMeanEarthRadius * kMeanEarthRadius *
                         deg_to_rad(r.lat_max_deg - r.lat_min_deg) *
                         deg_to_rad(r.lon_max_deg - r.lon_min_deg) * std::cos(mid_lat);
  const double target = std::max(6.0, area_m2 / (c.hub_spacing_m * c.hub_spacing_m));
  const double min_spacing_m = std::min(0.75 * c.hub_spacing_m, 0.6 * std::sqrt(area_m2 / target));
  const auto wanted = static_cast<std::size_t>(target);
  const double sin_lo = std::sin(deg_to_rad(r.lat_min_deg)),
               sin_hi = std::sin(deg_to_rad(r.lat_max_deg));
  std::vector<LatLon> hubs;
  for (std::size_t attempt = 0; attempt < 60 * wanted && hubs.size() < wanted; ++attempt) {
    // Uniform over the sphere's area inside the box.
    const LatLon p{rad_to_deg(std::asin(uniform(rng, sin_lo, sin_hi))),
                   uniform(rng, r.lon_min_deg, r.lon_max_deg)};
    const bool free = std::none_of(hubs.begin(), hubs.end(), [&](LatLon h) {
      return approx_distance_m(h, p) < min_spacing_m;
    });
    if (free) hubs.push_back(p);
  }
  return hubs;
}

/// Links of a relaxed Gabriel graph among each hub's nearest candidates: i-j is a link if no other
/// hub lies well inside the circle on i-j as diameter (kLinkBlockFactor).
std::vector<std::pair<std::size_t, std::size_t>> link_hubs(const std::vector<LatLon>& hubs) {
  const std::size_t n = hubs.size();
  std::vector<std::vector<std::size_t>> nearest(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::size_t>> d;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) d.emplace_back(approx_distance_m(hubs[i], hubs[j]), j);
    }
    const std::size_t k = std::min(kLinkCandidates, d.size());
    std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
    for (std::size_t m = 0; m < k; ++m) nearest[i].push_back(d[m].second);
  }
  std::vector<std::pair<std::size_t, std::size_t>> links;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j : nearest[i]) {
      if (j < i && std::find(nearest[j].begin(), nearest[j].end(), i) != nearest[j].end()) continue;
      const double dij = approx_distance_m(hubs[i], hubs[j]);
      const auto blocks = [&](std::size_t k) {
        if (k == i || k == j) return false;
        const double dik = approx_distance_m(hubs[i], hubs[k]),
                     djk = approx_distance_m(hubs[j], hubs[k]);
        return dik * dik + djk * djk < kLinkBlockFactor * dij * dij;
      };
      if (std::none_of(nearest[i].begin(), nearest[i].end(), blocks) &&
          std::none_of(nearest[j].begin(), nearest[j].end(), blocks)) {
        links.emplace_back(std::min(i, j), std::max(i, j));
      }
    }
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

/// Chains links into airways (sequences of hubs): from a random free link, each end goes on along
/// the free link that turns least, if it turns at most max_turn_deg.
std::vector<std::vector<std::size_t>> chain_links(
    const std::vector<LatLon>& hubs, const std::vector<std::pair<std::size_t, std::size_t>>& links,
    double max_turn_deg, double shared_link_probability, Rng& rng) {
  std::vector<std::vector<std::size_t>> at(hubs.size());
  for (std::size_t l = 0; l < links.size(); ++l) {
    at[links[l].first].push_back(l);
    at[links[l].second].push_back(l);
  }
  std::vector<std::size_t> order(links.size());
  for (std::size_t l = 0; l < order.size(); ++l) order[l] = l;
  for (std::size_t l = order.size(); l > 1; --l) {
    std::swap(
        order[l - 1],
        order[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<std::int64_t>(l) - 1))]);
  }
  std::vector<bool> used(links.size(), false);
  const auto other = [&](std::size_t l, std::size_t hub) {
    return links[l].first == hub ? links[l].second : links[l].first;
  };
  // Extends the chain's back end (hubs back() reached from hubs[size-2]) along free links; where
  // none goes on straight enough, sometimes along a link another airway already flies (the two
  // then share that segment, as real airways do on trunk routes), at most kMaxSharedLinks in a row.
  const auto extend = [&](std::vector<std::size_t>& chain) {
    std::size_t shared_run = 0;
    while (chain.size() <= kMaxLinksPerAirway) {
      const std::size_t from = chain[chain.size() - 2], here = chain.back();
      const double in_deg = wrap_360(bearing_deg(hubs[here], hubs[from]) + 180.0);
      const auto straightest = [&](bool free_only) {
        std::optional<std::size_t> best;
        double best_turn = max_turn_deg;
        for (std::size_t l : at[here]) {
          if (free_only == used[l]) continue;
          const std::size_t next = other(l, here);
          if (std::find(chain.begin(), chain.end(), next) != chain.end()) continue;
          const double turn = std::abs(wrap_180(bearing_deg(hubs[here], hubs[next]) - in_deg));
          if (turn <= best_turn) {
            best_turn = turn;
            best = l;
          }
        }
        return best;
      };
      std::optional<std::size_t> best = straightest(true);
      if (best) {
        shared_run = 0;
      } else if (shared_run < kMaxSharedLinks && uniform(rng, 0.0, 1.0) < shared_link_probability) {
        best = straightest(false);
        ++shared_run;
      }
      if (!best) return;
      used[*best] = true;
      chain.push_back(other(*best, here));
    }
  };
  std::vector<std::vector<std::size_t>> chains;
  for (std::size_t l : order) {
    if (used[l]) continue;
    used[l] = true;
    std::vector<std::size_t> chain{links[l].first, links[l].second};
    extend(chain);
    std::reverse(chain.begin(), chain.end());
    extend(chain);
    chains.push_back(std::move(chain));
  }
  return chains;
}

/// Builds the network's fixes and airways from hub chains: each link divided into legs.
void lay_airways(const AirwayGeneratorConfig& c, const std::vector<LatLon>& hubs,
                 const std::vector<std::vector<std::size_t>>& chains, Namer& namer, Rng& rng,
                 std::vector<Fix>& fixes, std::vector<Airway>& airways) {
  std::vector<std::size_t> hub_fix(hubs.size());
  for (std::size_t h = 0; h < hubs.size(); ++h) {
    hub_fix[h] = fixes.size();
    fixes.push_back({namer.fix_name(), hubs[h]});
  }
  // The intermediate fixes of each link, from its lower-numbered hub, laid once and shared by
  // every airway on the link.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> link_fixes;
  const auto lay_link = [&](std::size_t h0, std::size_t h1) {
    std::vector<std::size_t> out;
    const LatLon a = hubs[h0], b = hubs[h1];
    const double len_m = distance_m(a, b), brg = bearing_deg(a, b);
    const auto legs = static_cast<std::size_t>(
        std::max(1.0, std::round(len_m / (c.leg_m * uniform(rng, 0.7, 1.3)))));
    for (std::size_t i = 1; i < legs; ++i) {
      const double along =
          len_m * (static_cast<double>(i) + uniform(rng, -0.2, 0.2)) / static_cast<double>(legs);
      const LatLon on_link = destination(a, brg, along);
      const double lateral_m = normal(rng, 0.0, kLateralScatter_m);
      out.push_back(fixes.size());
      fixes.push_back({namer.fix_name(),
                       destination(on_link, wrap_360(bearing_deg(on_link, b) + 90.0), lateral_m)});
    }
    return out;
  };
  for (const std::vector<std::size_t>& chain : chains) {
    Airway aw{namer.designator(), {hub_fix[chain[0]]}};
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const std::size_t h0 = std::min(chain[k], chain[k + 1]),
                        h1 = std::max(chain[k], chain[k + 1]);
      auto it = link_fixes.find({h0, h1});
      if (it == link_fixes.end())
        it = link_fixes.emplace(std::pair{h0, h1}, lay_link(h0, h1)).first;
      if (chain[k] == h0) {
        aw.fixes.insert(aw.fixes.end(), it->second.begin(), it->second.end());
      } else {
        aw.fixes.insert(aw.fixes.end(), it->second.rbegin(), it->second.rend());
      }
      aw.fixes.push_back(hub_fix[chain[k + 1]]);
    }
    airways.push_back(std::move(aw));
  }
}

/// Gives some airways a parallel track at a constant lateral offset, on a random side.
void add_parallel_tracks(const AirwayGeneratorConfig& c, Namer& namer, Rng& rng,
                         std::vector<Fix>& fixes, std::vector<Airway>& airways) {
  const std::size_t original_count = airways.size();
  for (std::size_t a = 0; a < original_count; ++a) {
    if (airways[a].fixes.size() < 4 || uniform(rng, 0.0, 1.0) >= c.parallel_fraction) continue;
    const double offset_m = uniform(rng, c.parallel_min_m, c.parallel_max_m);
    const double side_deg = uniform(rng, 0.0, 1.0) < 0.5 ? 90.0 : -90.0;
    const std::vector<std::size_t>& f = airways[a].fixes;
    std::vector<LatLon> track;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const LatLon p = fixes[f[i]].position;
      const double out_deg = i + 1 < f.size() ? bearing_deg(p, fixes[f[i + 1]].position) : 0.0;
      const double in_deg =
          i > 0 ? wrap_360(bearing_deg(p, fixes[f[i - 1]].position) + 180.0) : out_deg;
      const double dir_deg = i + 1 < f.size() ? in_deg + 0.5 * wrap_180(out_deg - in_deg) : in_deg;
      // At a turn the offset grows so that the legs on both sides stay offset_m abeam.
      const double half_turn = deg_to_rad(0.5 * wrap_180(out_deg - in_deg));
      track.push_back(destination(p, wrap_360(dir_deg + side_deg), offset_m / std::cos(half_turn)));
    }
    if (!std::all_of(track.begin(), track.end(), [&](LatLon p) { return c.region.contains(p); }))
      continue;
    Airway twin{namer.designator(), {}};
    for (LatLon p : track) {
      twin.fixes.push_back(fixes.size());
      fixes.push_back({namer.fix_name(), p});
    }
    airways.push_back(std::move(twin));
  }
}

/// Inserts a fix wherever two legs intersect between fixes, so that crossing airways share it.
/// Returns false when there was nothing to insert.
bool insert_crossing_fixes(Namer& namer, std::vector<Fix>& fixes, std::vector<Airway>& airways) {
  const RouteNetwork net(fixes, airways);
  // Per airway: (along_m, fix) to insert.
  std::map<std::size_t, std::vector<std::pair<double, std::size_t>>> inserts;
  const auto nearest_end = [&](AirwayPoint p) -> std::optional<std::size_t> {
    const std::span<const Leg> legs = net.legs(p.airway);
    for (const Leg& leg : legs) {
      if (std::abs(p.along_m - leg.start_along_m) < kSnapToFix_m) return leg.from_fix;
      if (std::abs(p.along_m - leg.start_along_m - leg.length_m) < kSnapToFix_m) return leg.to_fix;
    }
    return std::nullopt;
  };
  std::vector<std::size_t> created;
  const auto new_fix_at = [&](LatLon p) {
    for (std::size_t f : created) {
      if (distance_m(fixes[f].position, p) < kSnapToFix_m) return f;
    }
    created.push_back(fixes.size());
    fixes.push_back({namer.fix_name(), p});
    return fixes.size() - 1;
  };
  for (const Crossing& x : net.crossings()) {
    if (x.fix) continue;
    // Near an existing fix of one of the legs, the other airway is routed through that fix.
    const std::optional<std::size_t> end_a = nearest_end(x.a), end_b = nearest_end(x.b);
    if (end_a) {
      inserts[x.b.airway].emplace_back(x.b.along_m, *end_a);
    } else if (end_b) {
      inserts[x.a.airway].emplace_back(x.a.along_m, *end_b);
    } else {
      const std::size_t fix = new_fix_at(x.point);
      inserts[x.a.airway].emplace_back(x.a.along_m, fix);
      inserts[x.b.airway].emplace_back(x.b.along_m, fix);
    }
  }
  for (auto& [a, list] : inserts) {
    std::sort(list.begin(), list.end());
    const std::vector<std::size_t>& old = airways[a].fixes;
    std::vector<std::size_t> merged;
    std::size_t next = 0;
    for (std::size_t i = 0; i < old.size(); ++i) {
      const double along = net.at_fix(a, i).along_m;
      for (; next < list.size() && list[next].first < along; ++next) {
        if (merged.empty() || merged.back() != list[next].second)
          merged.push_back(list[next].second);
      }
      if (merged.empty() || merged.back() != old[i]) merged.push_back(old[i]);
    }
    airways[a].fixes = std::move(merged);
  }
  return !inserts.empty();
}

}  // namespace

RouteNetwork generate_airways(const AirwayGeneratorConfig& config, Rng& rng) {
  if (!(config.hub_spacing_m > 0.0) || !(config.leg_m > 0.0) || !(config.parallel_min_m > 0.0) ||
      config.parallel_min_m > config.parallel_max_m) {
    throw std::invalid_argument(
        "airway generator: spacings must be positive and parallel_min_m <= parallel_max_m");
  }
  Namer namer(rng);
  const std::vector<LatLon> hubs = place_hubs(config, rng);
  const std::vector<std::vector<std::size_t>> chains =
      chain_links(hubs, link_hubs(hubs), config.max_turn_deg, config.shared_link_probability, rng);
  std::vector<Fix> fixes;
  std::vector<Airway> airways;
  lay_airways(config, hubs, chains, namer, rng, fixes, airways);
  add_parallel_tracks(config, namer, rng, fixes, airways);
  // Later passes catch the intersections that an earlier pass's rerouting uncovers (rare).
  for (int pass = 0; pass < 3; ++pass) {
    if (!insert_crossing_fixes(namer, fixes, airways)) break;
  }
  return RouteNetwork(std::move(fixes), std::move(airways));
}

}  // namespace atc::simulator
