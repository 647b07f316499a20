// The IDL's names of the ICD's enumerators ("CMD_CLIMB", "BASIS_DQN"): how JSON Lines of the
// topics (atc-echo, atc-loop's records) spell them.
#pragma once

#include <optional>
#include <string_view>

#include "atc/icd/types.hpp"

namespace atc::icd {

std::string_view idl_name(TrackSource v) noexcept;
std::string_view idl_name(Category v) noexcept;
std::string_view idl_name(Method v) noexcept;
std::string_view idl_name(ConflictState v) noexcept;
std::string_view idl_name(CommandKind v) noexcept;
std::string_view idl_name(Basis v) noexcept;
std::string_view idl_name(Unverified v) noexcept;
std::string_view idl_name(HealthState v) noexcept;

/// The enumerator whose IDL name is `name` ("CMD_CLIMB"), or nullopt: the inverse of idl_name.
template <class E>
std::optional<E> from_idl_name(std::string_view name) noexcept;

}  // namespace atc::icd
