// The ICD's plain types (atc/icd/types.hpp) on the wire: for each topic, a sample written
// (converted into the generated type, every string and sequence checked against its bound) or
// taken (converted back). Writer<T> and Reader<T> call these. One converter file per topic in
// idl/src/ (<topic>_codec.cpp); no program includes the generated types.
#pragma once

#include "atc/dds/endpoint.hpp"
#include "atc/icd/types.hpp"

namespace atc::dds::detail {

/// What a write does with its sample (WriterCore's write, end_instance, dispose_instance).
enum class WriteOp { kWrite, kEnd, kDispose };

WriteResult send(WriterCore& core, WriteOp op, const icd::Track& sample);
WriteResult send(WriterCore& core, WriteOp op, const icd::FlightPlan& sample);
WriteResult send(WriterCore& core, WriteOp op, const icd::Clearance& sample);
WriteResult send(WriterCore& core, WriteOp op, const icd::Conflict& sample);
WriteResult send(WriterCore& core, WriteOp op, const icd::Advisory& sample);
WriteResult send(WriterCore& core, WriteOp op, const icd::ServiceHealth& sample);

/// Takes one sample into `sample` (converted); false when none is waiting.
bool take_next(ReaderCore& core, icd::Track& sample, SampleMeta& meta);
bool take_next(ReaderCore& core, icd::FlightPlan& sample, SampleMeta& meta);
bool take_next(ReaderCore& core, icd::Clearance& sample, SampleMeta& meta);
bool take_next(ReaderCore& core, icd::Conflict& sample, SampleMeta& meta);
bool take_next(ReaderCore& core, icd::Advisory& sample, SampleMeta& meta);
bool take_next(ReaderCore& core, icd::ServiceHealth& sample, SampleMeta& meta);

}  // namespace atc::dds::detail
