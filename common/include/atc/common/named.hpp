// Enumerations read and written by name (configuration choices, log levels).
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace atc::common {

/// One name of an enumeration and its value.
template <class E>
struct Named {
  std::string_view name;
  E value;
};

/// The name of `value` among `names` ("?" if none has it).
template <class E>
std::string_view name_of(std::span<const Named<E>> names, E value) {
  for (const Named<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

/// The value named `name`, if one is.
template <class E>
std::optional<E> value_named(std::span<const Named<E>> names, std::string_view name) {
  for (const Named<E>& n : names)
    if (n.name == name) return n.value;
  return std::nullopt;
}

}  // namespace atc::common
