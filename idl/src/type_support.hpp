// The type support registered for each topic: it refuses over-long strings and sequences
// instead of truncating them (private to atm_dds).
#pragma once

#include <cstddef>
#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "atc/dds/topics.hpp"
#include "atc/icd/limits.hpp"

namespace atc::dds::detail {

/// A new type support for `topic`, owned by the caller (a TypeSupport). Same type name, wire
/// format (plain CDR) and key as the generated one. On every topic, deserialize() first reads
/// the payload's strings and sequences and, when one exceeds its IDL bound, refuses the sample
/// (returns false: Fast DDS drops it) and counts it in refused_on_this_thread(), where the
/// generated code would truncate it silently. A refused or malformed sample leaves the default
/// sample (empty key) in the output, never a partial one.
eprosima::fastdds::dds::TopicDataType* new_type_support(Topic topic);

/// Samples refused as too long by deserialisations on the calling thread since it started.
/// Fast DDS deserialises a taken sample on the taking thread, so the difference across a take
/// is what that take refused; the deserialisations Fast DDS makes on its own threads (the key
/// of a sample sent without a key hash) never reach a reader's count.
std::uint64_t refused_on_this_thread() noexcept;

}  // namespace atc::dds::detail
