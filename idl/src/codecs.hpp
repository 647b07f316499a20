// The converters between the ICD's plain types and the generated ones, one file per topic
// (private to atm_dds; tests/dds checks each both ways).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/codec.hpp"
#include "atc/icd/limits.hpp"
#include "atm.h"

namespace atc::dds::detail {

atm::Track to_idl(const icd::Track& s, BoundCheck& check);
icd::Track from_idl(const atm::Track& s);
atm::FlightPlan to_idl(const icd::FlightPlan& s, BoundCheck& check);
icd::FlightPlan from_idl(const atm::FlightPlan& s);
atm::Clearance to_idl(const icd::Clearance& s, BoundCheck& check);
icd::Clearance from_idl(const atm::Clearance& s);
atm::Conflict to_idl(const icd::Conflict& s, BoundCheck& check);
icd::Conflict from_idl(const atm::Conflict& s);
atm::Resolution to_idl(const icd::Resolution& s, BoundCheck& check, std::size_t index);
icd::Resolution from_idl(const atm::Resolution& s);
atm::Advisory to_idl(const icd::Advisory& s, BoundCheck& check);
icd::Advisory from_idl(const atm::Advisory& s);
atm::ServiceHealth to_idl(const icd::ServiceHealth& s, BoundCheck& check);
icd::ServiceHealth from_idl(const atm::ServiceHealth& s);

/// The bound N of a generated string field's type fixed_string<N> (for static_asserts against
/// atc/icd/limits.hpp).
template <class Field>
constexpr std::size_t bound_of() {
  return std::remove_cvref_t<Field>::max_size;
}

/// An enumerator of the IDL's enumeration as the ICD type's, whose last enumerator is `kLast`:
/// the two are in the same order (static_asserts in each codec). A value beyond the last (a
/// foreign writer's) reads as the first.
template <class To, To kLast, class From>
To same_enumerator(From v) noexcept {
  const auto i = static_cast<std::uint32_t>(v);
  return i <= static_cast<std::uint32_t>(kLast) ? static_cast<To>(i) : To{};
}

/// Converts `sample`, then writes, ends or disposes it (refused when a value exceeds its bound).
template <class Icd>
WriteResult send_converted(WriterCore& core, WriteOp op, const Icd& sample) {
  BoundCheck check;
  const auto idl = to_idl(sample, check);
  switch (op) {
    case WriteOp::kEnd:
      return core.end_instance(&idl, check);
    case WriteOp::kDispose:
      return core.dispose_instance(&idl, check);
    case WriteOp::kWrite:
      break;
  }
  return core.write(&idl, check);
}

/// Takes one sample of the generated type `Idl` and converts it into `sample`.
template <class Idl, class Icd>
bool take_converted(ReaderCore& core, Icd& sample, SampleMeta& meta) {
  Idl idl;
  if (!core.take_next(&idl, meta)) return false;
  sample = from_idl(idl);
  return true;
}

}  // namespace atc::dds::detail
