// Participant creation from an XML profile, and per-topic type registration.
#include "atc/dds/participant.hpp"

#include <chrono>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>

#include "atc/common/domain.hpp"
#include "atc/dds/error.hpp"
#include "participant_impl.hpp"
#include "type_support.hpp"

namespace atc::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace detail {

ParticipantImpl::~ParticipantImpl() {
  if (participant != nullptr) {
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
}

fdds::Topic* ParticipantImpl::topic(Topic topic) {
  std::lock_guard lock(mutex);
  if (auto it = topics.find(topic); it != topics.end()) {
    return it->second;
  }
  fdds::TypeSupport type(new_type_support(topic));
  // No type information or type object: Cyclone DDS rejects what Fast DDS 2.9 would announce.
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register DDS type " + std::string(type_name(topic)));
  }
  fdds::Topic* t =
      participant->create_topic(std::string(topic_name(topic)), std::string(type_name(topic)),
                                participant->get_default_topic_qos());
  if (t == nullptr) {
    throw DdsError("cannot create DDS topic " + std::string(topic_name(topic)));
  }
  topics.emplace(topic, t);
  return t;
}

}  // namespace detail

ParticipantOptions participant_options(int domain, const std::string& profile) {
  const bool names_file = profile.find('/') != std::string::npos || profile.ends_with(".xml");
  if (!names_file)
    return ParticipantOptions{.domain_id = domain, .profile = profile, .profile_file = {}};
  const std::filesystem::path file(profile);
  return ParticipantOptions{
      .domain_id = domain, .profile = file.stem().string(), .profile_file = file};
}

Participant::Participant(const ParticipantOptions& options)
    : impl_(std::make_shared<detail::ParticipantImpl>()) {
  if (options.domain_id < 0 || options.domain_id > common::kMaxDomainId) {
    throw ConfigError("DDS domain id " + std::to_string(options.domain_id) + " is outside 0.." +
                      std::to_string(common::kMaxDomainId));
  }
  impl_->domain_id = options.domain_id;
  impl_->profile = options.profile;
  impl_->profile_file = find_profile_file(options.profile, options.profile_file);

  // Load the profiles before anything reads a default QoS, or Fast DDS ignores them.
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const ReturnCode_t loaded = factory->load_XML_profiles_file(impl_->profile_file.string());
  if (options.participant_id < 0 && options.lease.count() <= 0) {
    impl_->participant = factory->create_participant_with_profile(
        static_cast<fdds::DomainId_t>(options.domain_id), options.profile);
  } else {
    fdds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile(options.profile, qos) ==
        ReturnCode_t::RETCODE_OK) {
      if (options.participant_id >= 0) qos.wire_protocol().participant_id = options.participant_id;
      if (options.lease.count() > 0) {
        const double lease_s = std::chrono::duration<double>(options.lease).count();
        auto& discovery = qos.wire_protocol().builtin.discovery_config;
        discovery.leaseDuration = eprosima::fastrtps::Duration_t(lease_s);
        discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(lease_s / 5.0);
      }
      impl_->participant =
          factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos);
    }
  }
  if (impl_->participant == nullptr) {
    if (loaded != ReturnCode_t::RETCODE_OK) {
      throw ConfigError("cannot load DDS profile file " + impl_->profile_file.string());
    }
    throw ConfigError("cannot create a DDS participant from profile '" + options.profile + "' of " +
                      impl_->profile_file.string() + " on domain " +
                      std::to_string(options.domain_id));
  }
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->publisher == nullptr || impl_->subscriber == nullptr) {
    throw DdsError("cannot create the DDS publisher or subscriber");
  }
}

Participant::~Participant() = default;

int Participant::domain_id() const noexcept { return impl_->domain_id; }
const std::string& Participant::profile() const noexcept { return impl_->profile; }
const std::filesystem::path& Participant::profile_file() const noexcept {
  return impl_->profile_file;
}

}  // namespace atc::dds
