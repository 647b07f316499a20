// The Fast DDS side of a Participant, shared by the endpoints (private to atm_dds).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

#include "atc/dds/topics.hpp"

namespace atc::dds::detail {

struct ParticipantImpl {
  ParticipantImpl() = default;
  ParticipantImpl(const ParticipantImpl&) = delete;
  ParticipantImpl& operator=(const ParticipantImpl&) = delete;
  /// Deletes every entity, then the participant.
  ~ParticipantImpl();

  /// The Fast DDS topic (its type registered on first use). Throws DdsError. Thread safe.
  eprosima::fastdds::dds::Topic* topic(Topic topic);

  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
  int domain_id = 0;
  std::string profile;
  std::filesystem::path profile_file;
  std::mutex mutex;  ///< guards topics and entity creation
  std::map<Topic, eprosima::fastdds::dds::Topic*> topics;
};

}  // namespace atc::dds::detail
