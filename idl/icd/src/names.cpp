// The IDL's enumerator names, in atm.idl's order.
#include "atc/icd/names.hpp"

#include <array>
#include <cstddef>

namespace atc::icd {
namespace {

template <std::size_t N, class E>
std::string_view pick(const std::array<std::string_view, N>& names, E v) noexcept {
  const auto i = static_cast<std::size_t>(v);
  return i < N ? names[i] : std::string_view("UNKNOWN");
}

constexpr std::array<std::string_view, 4> kSources{"SOURCE_SIMULATED", "SOURCE_ADSB",
                                                   "SOURCE_RADAR", "SOURCE_FUSED"};
constexpr std::array<std::string_view, 3> kCategories{"CATEGORY_SAME", "CATEGORY_RECIPROCAL",
                                                      "CATEGORY_CROSSING"};
constexpr std::array<std::string_view, 2> kMethods{"METHOD_INTENT", "METHOD_STATE"};
constexpr std::array<std::string_view, 3> kConflictStates{"CONFLICT_PREDICTED",
                                                          "CONFLICT_RESOLVING", "CONFLICT_ENDED"};
constexpr std::array<std::string_view, 9> kCommandKinds{
    "CMD_NONE",      "CMD_CLIMB",       "CMD_DESCEND",      "CMD_SPEED_UP", "CMD_SLOW_DOWN",
    "CMD_DIRECT_TO", "CMD_OFFSET_LEFT", "CMD_OFFSET_RIGHT", "CMD_RESUME"};
constexpr std::array<std::string_view, 6> kBases{"BASIS_DQN",     "BASIS_SEARCH",  "BASIS_URGENT",
                                                 "BASIS_CLUSTER", "BASIS_PENDING", "BASIS_RESUME"};
constexpr std::array<std::string_view, 6> kUnverified{
    "UNVERIFIED_NONE",          "UNVERIFIED_SEARCHING",  "UNVERIFIED_TOO_LATE",
    "UNVERIFIED_NO_SEPARATION", "UNVERIFIED_INSTRUCTED", "UNVERIFIED_NO_INTENT"};
constexpr std::array<std::string_view, 3> kHealthStates{"HEALTH_STARTING", "HEALTH_RUNNING",
                                                        "HEALTH_DEGRADED"};

template <std::size_t N, class E>
std::optional<E> find(const std::array<std::string_view, N>& names,
                      std::string_view name) noexcept {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace

std::string_view idl_name(TrackSource v) noexcept { return pick(kSources, v); }
std::string_view idl_name(Category v) noexcept { return pick(kCategories, v); }
std::string_view idl_name(Method v) noexcept { return pick(kMethods, v); }
std::string_view idl_name(ConflictState v) noexcept { return pick(kConflictStates, v); }
std::string_view idl_name(CommandKind v) noexcept { return pick(kCommandKinds, v); }
std::string_view idl_name(Basis v) noexcept { return pick(kBases, v); }
std::string_view idl_name(Unverified v) noexcept { return pick(kUnverified, v); }
std::string_view idl_name(HealthState v) noexcept { return pick(kHealthStates, v); }

template <>
std::optional<TrackSource> from_idl_name(std::string_view name) noexcept {
  return find<4, TrackSource>(kSources, name);
}
template <>
std::optional<Category> from_idl_name(std::string_view name) noexcept {
  return find<3, Category>(kCategories, name);
}
template <>
std::optional<Method> from_idl_name(std::string_view name) noexcept {
  return find<2, Method>(kMethods, name);
}
template <>
std::optional<ConflictState> from_idl_name(std::string_view name) noexcept {
  return find<3, ConflictState>(kConflictStates, name);
}
template <>
std::optional<CommandKind> from_idl_name(std::string_view name) noexcept {
  return find<9, CommandKind>(kCommandKinds, name);
}
template <>
std::optional<Basis> from_idl_name(std::string_view name) noexcept {
  return find<6, Basis>(kBases, name);
}
template <>
std::optional<Unverified> from_idl_name(std::string_view name) noexcept {
  return find<6, Unverified>(kUnverified, name);
}
template <>
std::optional<HealthState> from_idl_name(std::string_view name) noexcept {
  return find<3, HealthState>(kHealthStates, name);
}

}  // namespace atc::icd
