// Plain Fast DDS endpoints with chosen QoS, to probe what the atm_dds endpoints offer and send.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>

#include "atc/dds/topics.hpp"

namespace atc::dds::test {

/// A participant of its own ("local" profile, loaded by a Participant under test first).
class RawProbe {
 public:
  explicit RawProbe(int domain) {
    namespace f = eprosima::fastdds::dds;
    f::DomainParticipantQos qos;  // profiles are loaded already by the Participant under test
    f::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile("local", qos);
    participant_ = f::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<f::DomainId_t>(domain), qos);
    publisher_ = participant_->create_publisher(f::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(f::SUBSCRIBER_QOS_DEFAULT);
  }
  ~RawProbe() {
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }
  RawProbe(const RawProbe&) = delete;
  RawProbe& operator=(const RawProbe&) = delete;

  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(Topic t) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    type.register_type(participant_);
    return participant_->create_topic(std::string(topic_name(t)), std::string(type_name(t)),
                                      eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  }
  eprosima::fastdds::dds::DataReader* reliable_reader(eprosima::fastdds::dds::Topic* t) {
    eprosima::fastdds::dds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
    qos.reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
    return subscriber_->create_datareader(t, qos);
  }
  eprosima::fastdds::dds::DataReader* transient_local_reader(eprosima::fastdds::dds::Topic* t) {
    eprosima::fastdds::dds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
    qos.reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return subscriber_->create_datareader(t, qos);
  }
  eprosima::fastdds::dds::DataReader* deep_reader(eprosima::fastdds::dds::Topic* t) {
    eprosima::fastdds::dds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
    qos.reliability().kind = eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 10;
    return subscriber_->create_datareader(t, qos);
  }
  eprosima::fastdds::dds::DataWriter* best_effort_writer(eprosima::fastdds::dds::Topic* t) {
    eprosima::fastdds::dds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
    qos.reliability().kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
    return publisher_->create_datawriter(t, qos);
  }
  static int matched(eprosima::fastdds::dds::DataReader* r) {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    r->get_subscription_matched_status(s);
    return s.current_count;
  }
  static int matched(eprosima::fastdds::dds::DataWriter* w) {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    w->get_publication_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace atc::dds::test
