// Writer and reader cores: ICD QoS and resource limits, bound checks, end of instance, wait-set.
#include "atc/dds/endpoint.hpp"

#include <atomic>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <mutex>
#include <thread>
#include <vector>

#include "atc/dds/error.hpp"
#include "atc/dds/participant.hpp"
#include "atm.h"
#include "participant_impl.hpp"
#include "type_support.hpp"

namespace atc::dds::detail {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

void check_sequences(Topic topic, const void* sample, BoundCheck& check) {
  switch (topic) {
    case Topic::kFlightPlans:
      check.check_size(static_cast<const atm::FlightPlan*>(sample)->route().size(),
                       icd::kRouteWaypoints, "FlightPlan.route");
      break;
    case Topic::kAdvisories:
      check.check_size(static_cast<const atm::Advisory*>(sample)->ranked().size(),
                       icd::kRankedResolutions, "Advisory.ranked");
      break;
    case Topic::kHealth:
      check.check_size(static_cast<const atm::ServiceHealth*>(sample)->rejected_by_reason().size(),
                       icd::kReasonCounts, "ServiceHealth.rejected_by_reason");
      break;
    case Topic::kTracks:
    case Topic::kClearances:
    case Topic::kConflicts:
      break;
  }
}

// The ICD's QoS for a topic, and limits for >= 10,000 instances, whatever the XML says.
template <class Qos>
void apply_icd_qos(Qos& qos, Topic topic, std::int32_t history_depth = 1) {
  const TopicQos icd = topic_qos(topic);
  qos.reliability().kind =
      icd.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      icd.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = history_depth;
  qos.resource_limits().max_instances = kMaxInstances;
  // Fast DDS requires max_samples >= max_instances x max_samples_per_instance (a limit, not an
  // allocation: allocated_samples is what is reserved).
  qos.resource_limits().max_samples = kMaxSamples * history_depth;
  qos.resource_limits().max_samples_per_instance = history_depth;
  qos.resource_limits().allocated_samples = kAllocatedSamples;
}

std::string rc_text(const ReturnCode_t& rc) { return "return code " + std::to_string(rc()); }

InstanceState state_of(fdds::InstanceStateKind kind) {
  if (kind == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
    return InstanceState::kDisposed;
  }
  if (kind == fdds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) {
    return InstanceState::kNoWriters;
  }
  return InstanceState::kAlive;
}

template <class CountFn>
bool wait_for_count(CountFn count_fn, std::size_t count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (count_fn() < count) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

struct WriterCore::Impl {
  std::shared_ptr<ParticipantImpl> participant;
  Topic topic = Topic::kTracks;
  fdds::DataWriter* writer = nullptr;
  std::atomic<std::uint64_t> refused_too_long{0};
  std::atomic<std::uint64_t> failed{0};

  // Bound checks shared by write() and end_instance(); empty result when the sample may go.
  WriteResult refuse_if_too_long(const void* sample, const BoundCheck& check) {
    BoundCheck sequences;
    check_sequences(topic, sample, sequences);
    if (check.ok() && sequences.ok()) {
      return {};
    }
    refused_too_long.fetch_add(1, std::memory_order_relaxed);
    std::string msg = check.message();
    if (!sequences.ok()) {
      msg += (msg.empty() ? "" : "; ") + sequences.message();
    }
    return {WriteStatus::kTooLong,
            std::string(topic_name(topic)) + ": value too long, not written: " + msg};
  }

  WriteResult fail(const char* what, const ReturnCode_t& rc) {
    failed.fetch_add(1, std::memory_order_relaxed);
    return {WriteStatus::kDdsError,
            std::string(topic_name(topic)) + ": " + what + " failed (" + rc_text(rc) + ")"};
  }
};

WriterCore::WriterCore(const Participant& participant, Topic topic)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = participant.impl();
  impl_->topic = topic;
  ParticipantImpl& p = *impl_->participant;
  fdds::Topic* t = p.topic(topic);
  std::lock_guard lock(p.mutex);
  fdds::DataWriterQos qos = p.publisher->get_default_datawriter_qos();
  apply_icd_qos(qos, topic);
  impl_->writer = p.publisher->create_datawriter(t, qos);
  if (impl_->writer == nullptr) {
    throw DdsError("cannot create a DDS writer on " + std::string(topic_name(topic)));
  }
}

WriterCore::~WriterCore() {
  std::lock_guard lock(impl_->participant->mutex);
  impl_->participant->publisher->delete_datawriter(impl_->writer);
}

WriteResult WriterCore::write(const void* sample, const BoundCheck& check) {
  if (WriteResult refused = impl_->refuse_if_too_long(sample, check); !refused.ok()) {
    return refused;
  }
  // Fast DDS takes a non-const pointer but only serialises the sample.
  void* data = const_cast<void*>(sample);
  const ReturnCode_t rc = impl_->writer->write(data, fdds::HANDLE_NIL);
  if (rc != ReturnCode_t::RETCODE_OK) {
    return impl_->fail("write", rc);
  }
  return {};
}

WriteResult WriterCore::end_instance(const void* sample, const BoundCheck& check) {
  if (WriteResult refused = impl_->refuse_if_too_long(sample, check); !refused.ok()) {
    return refused;
  }
  if (const ReturnCode_t rc = impl_->writer->write(const_cast<void*>(sample), fdds::HANDLE_NIL);
      rc != ReturnCode_t::RETCODE_OK) {
    return impl_->fail("write of the final sample", rc);
  }
  return dispose_instance(sample, check);
}

WriteResult WriterCore::dispose_instance(const void* sample, const BoundCheck& check) {
  if (WriteResult refused = impl_->refuse_if_too_long(sample, check); !refused.ok()) {
    return refused;
  }
  void* data = const_cast<void*>(sample);
  fdds::DataWriter& w = *impl_->writer;
  if (const ReturnCode_t rc = w.dispose(data, fdds::HANDLE_NIL); rc != ReturnCode_t::RETCODE_OK) {
    return impl_->fail("dispose", rc);
  }
  // Unregistering frees the instance's slot in the writer (a dispose alone keeps it).
  if (const ReturnCode_t rc = w.unregister_instance(data, fdds::HANDLE_NIL);
      rc != ReturnCode_t::RETCODE_OK) {
    return impl_->fail("unregister", rc);
  }
  return {};
}

std::size_t WriterCore::matched_readers() const {
  fdds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count > 0 ? static_cast<std::size_t>(status.current_count) : 0U;
}

bool WriterCore::wait_for_readers(std::size_t count, std::chrono::milliseconds timeout) const {
  return wait_for_count([this] { return matched_readers(); }, count, timeout);
}

std::uint64_t WriterCore::refused_too_long() const noexcept {
  return impl_->refused_too_long.load(std::memory_order_relaxed);
}
std::uint64_t WriterCore::failed() const noexcept {
  return impl_->failed.load(std::memory_order_relaxed);
}
Topic WriterCore::topic() const noexcept { return impl_->topic; }

namespace {

InstanceKey to_key(const fdds::InstanceHandle_t& handle) {
  InstanceKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) {
    key[i] = handle.value[i];
  }
  return key;
}

}  // namespace

struct ReaderCore::Impl : public fdds::DataReaderListener {
  std::shared_ptr<ParticipantImpl> participant;
  Topic topic = Topic::kTracks;
  fdds::DataReader* reader = nullptr;
  fdds::GuardCondition wake;
  fdds::WaitSet wait_set;
  std::mutex gone_mutex;
  std::vector<InstanceKey> gone_writers;  ///< guarded by gone_mutex
  std::atomic<std::uint64_t> refused_too_long{0};

  // Runs on a Fast DDS thread: record and wake, nothing else; never throws.
  void on_subscription_matched(fdds::DataReader* /*reader*/,
                               const fdds::SubscriptionMatchedStatus& info) override {
    if (info.current_count_change >= 0) {
      return;
    }
    try {
      std::lock_guard lock(gone_mutex);
      gone_writers.push_back(to_key(info.last_publication_handle));
    } catch (...) {  // NOLINT(bugprone-empty-catch): out of memory; the next sample revives it
    }
    wake.set_trigger_value(true);
  }
};

ReaderCore::ReaderCore(const Participant& participant, Topic topic, std::size_t history_depth)
    : impl_(std::make_unique<Impl>()) {
  if (history_depth < 1 || history_depth > kMaxHistoryDepth)
    throw DdsError("a reader keeps 1 to " + std::to_string(kMaxHistoryDepth) +
                   " samples per instance, not " + std::to_string(history_depth));
  impl_->participant = participant.impl();
  impl_->topic = topic;
  ParticipantImpl& p = *impl_->participant;
  fdds::Topic* t = p.topic(topic);
  {
    std::lock_guard lock(p.mutex);
    fdds::DataReaderQos qos = p.subscriber->get_default_datareader_qos();
    apply_icd_qos(qos, topic, static_cast<std::int32_t>(history_depth));
    impl_->reader = p.subscriber->create_datareader(t, qos, impl_.get(),
                                                    fdds::StatusMask::subscription_matched());
  }
  if (impl_->reader == nullptr) {
    throw DdsError("cannot create a DDS reader on " + std::string(topic_name(topic)));
  }
  fdds::StatusCondition& cond = impl_->reader->get_statuscondition();
  cond.set_enabled_statuses(fdds::StatusMask::data_available());
  impl_->wait_set.attach_condition(cond);
  impl_->wait_set.attach_condition(impl_->wake);
}

ReaderCore::~ReaderCore() {
  impl_->reader->set_listener(nullptr);
  impl_->wait_set.detach_condition(impl_->wake);
  impl_->wait_set.detach_condition(impl_->reader->get_statuscondition());
  std::lock_guard lock(impl_->participant->mutex);
  impl_->participant->subscriber->delete_datareader(impl_->reader);
}

bool ReaderCore::wait(std::chrono::nanoseconds timeout) {
  const auto ns = timeout.count() > 0 ? timeout.count() : 0;
  const eprosima::fastrtps::Duration_t duration(static_cast<std::int32_t>(ns / 1'000'000'000),
                                                static_cast<std::uint32_t>(ns % 1'000'000'000));
  fdds::ConditionSeq active;
  const ReturnCode_t rc = impl_->wait_set.wait(active, duration);
  if (impl_->wake.get_trigger_value()) {
    impl_->wake.set_trigger_value(false);
  }
  return rc == ReturnCode_t::RETCODE_OK;
}

bool ReaderCore::take_next(void* sample, SampleMeta& meta) {
  fdds::SampleInfo info;
  // A sample the type support refuses is dropped by Fast DDS inside this call, which goes on
  // to the next one: only this thread's refusal count tells that it was there.
  const std::uint64_t refused_before = refused_on_this_thread();
  const ReturnCode_t rc = impl_->reader->take_next_sample(sample, &info);
  impl_->refused_too_long.fetch_add(refused_on_this_thread() - refused_before,
                                    std::memory_order_relaxed);
  if (rc != ReturnCode_t::RETCODE_OK) {
    return false;
  }
  meta.valid_data = info.valid_data;
  meta.state = state_of(info.instance_state);
  meta.reception_time_ns = info.reception_timestamp.to_ns();
  meta.source_time_ns = info.source_timestamp.to_ns();
  meta.instance = to_key(info.instance_handle);
  meta.writer = to_key(info.publication_handle);
  return true;
}

bool ReaderCore::take_gone_writer(InstanceKey& writer) {
  std::lock_guard lock(impl_->gone_mutex);
  if (impl_->gone_writers.empty()) {
    return false;
  }
  writer = impl_->gone_writers.back();
  impl_->gone_writers.pop_back();
  return true;
}

void ReaderCore::wake() { impl_->wake.set_trigger_value(true); }

std::size_t ReaderCore::matched_writers() const {
  fdds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return status.current_count > 0 ? static_cast<std::size_t>(status.current_count) : 0U;
}

bool ReaderCore::wait_for_writers(std::size_t count, std::chrono::milliseconds timeout) const {
  return wait_for_count([this] { return matched_writers(); }, count, timeout);
}

std::uint64_t ReaderCore::refused_too_long() const noexcept {
  return impl_->refused_too_long.load(std::memory_order_relaxed);
}

Topic ReaderCore::topic() const noexcept { return impl_->topic; }

}  // namespace atc::dds::detail
