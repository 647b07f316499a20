// Domain id precedence and validation; profile file search and the topic table.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "atc/common/domain.hpp"
#include "atc/dds/error.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/profiles.hpp"
#include "atc/dds/topics.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using common::DomainSources;
using common::resolve_domain;

TEST(DdsDomain, FlagThenEnvironmentThenConfigThenZero) {
  EXPECT_EQ(resolve_domain(DomainSources{.flag = 7, .environment = "8", .config = 9}), 7);
  EXPECT_EQ(resolve_domain(DomainSources{.flag = {}, .environment = "8", .config = 9}), 8);
  EXPECT_EQ(resolve_domain(DomainSources{.flag = {}, .environment = {}, .config = 9}), 9);
  EXPECT_EQ(resolve_domain(DomainSources{}), 0);
  EXPECT_EQ(resolve_domain(DomainSources{.flag = 232, .environment = {}, .config = {}}), 232);
}

TEST(DdsProfiles, AProfileNamesAProfileOrAFile) {
  ParticipantOptions o = participant_options(12, "multihost");
  EXPECT_EQ(o.domain_id, 12);
  EXPECT_EQ(o.profile, "multihost");
  EXPECT_TRUE(o.profile_file.empty());
  o = participant_options(12, "/opt/atc/dds/site-a.xml");
  EXPECT_EQ(o.profile, "site-a");
  EXPECT_EQ(o.profile_file, std::filesystem::path("/opt/atc/dds/site-a.xml"));
  EXPECT_EQ(participant_options(0, "mine.xml").profile_file, std::filesystem::path("mine.xml"));
}

TEST(DdsDomain, OutOfRangeOrGarbageIsAClearError) {
  try {
    resolve_domain(DomainSources{.flag = 233, .environment = {}, .config = {}});
    FAIL() << "233 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--domain"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0..232"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_domain(DomainSources{.flag = -1, .environment = {}, .config = {}}),
               ConfigError);
  EXPECT_THROW(resolve_domain(DomainSources{.flag = {}, .environment = "12x", .config = {}}),
               ConfigError);
  EXPECT_THROW(resolve_domain(DomainSources{.flag = {}, .environment = "", .config = {}}),
               ConfigError);
  EXPECT_THROW(resolve_domain(DomainSources{.flag = {}, .environment = {}, .config = 500}),
               ConfigError);
}

TEST(DdsProfiles, FoundThroughTheEnvironmentDirectory) {
  ASSERT_EQ(setenv("ATC_DDS_PROFILES", ATC_DDS_PROFILE_DIR, 1), 0);
  EXPECT_EQ(find_profile_file("local-udp"),
            std::filesystem::path(ATC_DDS_PROFILE_DIR) / "local-udp.xml");
  EXPECT_THROW(find_profile_file("no-such-profile"), ConfigError);
  EXPECT_THROW(find_profile_file("local", "/nonexistent/local.xml"), ConfigError);
  unsetenv("ATC_DDS_PROFILES");
}

TEST(DdsProfiles, UnknownProfileNameInAnExistingFileIsAConfigError) {
  ParticipantOptions options = local_options(domain_id(kBounds));
  options.profile = "not-in-the-file";
  EXPECT_THROW(Participant{options}, ConfigError);
}

TEST(DdsTopics, NamesAndQosFollowTheIcd) {
  EXPECT_EQ(topic_from_name("atm/tracks"), Topic::kTracks);
  EXPECT_EQ(topic_from_name("atm/health"), Topic::kHealth);
  EXPECT_FALSE(topic_from_name("atm/track").has_value());
  EXPECT_FALSE(topic_qos(Topic::kTracks).reliable);
  EXPECT_FALSE(topic_qos(Topic::kHealth).transient_local);
  for (Topic t : {Topic::kFlightPlans, Topic::kClearances, Topic::kConflicts, Topic::kAdvisories}) {
    EXPECT_TRUE(topic_qos(t).reliable) << topic_name(t);
    EXPECT_TRUE(topic_qos(t).transient_local) << topic_name(t);
  }
  EXPECT_EQ(type_name(Topic::kHealth), "atm::ServiceHealth");
}

}  // namespace
}  // namespace atc::dds::test
