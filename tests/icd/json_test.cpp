// The ICD messages' JSON form read back: every field of every message, and the errors that name
// the field of a form that is not to_json's.
#include "atc/icd/json.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "atc/icd/names.hpp"

namespace atc::icd {
namespace {

using json = nlohmann::ordered_json;

Resolution resolution() {
  return {"4CA123", "EIN12", CommandKind::kClimb,   609.6, 11277.6, "BOMBI", 3, 0.75F, true,
          12345.5,  310.25,  "EIN12 climb to FL370"};
}

TEST(IcdJson, EveryMessageReadsBackAsWritten) {
  const Track track{
      "4CA123", "EIN12", 0x4CA123, "A320", 1'533'110'400'123'456'789, 53.4213, -6.27, 10972.8,
      7.62,     231.5,   271.25,   -5.2,   TrackSource::kFused};
  EXPECT_EQ(from_json<Track>(to_json(track)), track);
  const FlightPlan plan{"EIN12",
                        "A320",
                        {{"DUB", 53.4, -6.2}, {"BOMBI", 53.9, -3.1}},
                        1,
                        11277.6,
                        128.6,
                        -1852.0,
                        1'533'110'400'000'000'000};
  EXPECT_EQ(from_json<FlightPlan>(to_json(plan)), plan);
  const Conflict conflict{"4CA123~4CA124",
                          "4CA123",
                          "4CA124",
                          "EIN12",
                          "RYR34",
                          10,
                          20,
                          30,
                          25,
                          8100.5,
                          120.0,
                          53.5,
                          -5.0,
                          10972.8,
                          Category::kCrossing,
                          Method::kState,
                          ConflictState::kResolving};
  EXPECT_EQ(from_json<Conflict>(to_json(conflict)), conflict);
  EXPECT_EQ(from_json<Resolution>(to_json(resolution())), resolution());
  const Advisory advisory{"4CA123~4CA124",
                          "4CA123",
                          "4CA124",
                          10,
                          20,
                          Category::kSame,
                          ConflictState::kPredicted,
                          Basis::kSearch,
                          Unverified::kNone,
                          "4CA124",
                          9,
                          {resolution(), resolution()},
                          "0123456789ab",
                          1234};
  EXPECT_EQ(from_json<Advisory>(to_json(advisory)), advisory);
  const Clearance clearance{"EIN12", "4CA123",        CommandKind::kDirectTo, 0.0, 0.0, "BOMBI", 4,
                            77,      "4CA123~4CA124", "atc-controller"};
  EXPECT_EQ(from_json<Clearance>(to_json(clearance)), clearance);
  const ServiceHealth health{"atc-advisor@host",
                             1,
                             2,
                             3,
                             4,
                             5,
                             6,
                             7,
                             8,
                             9,
                             {{"stale", 3}, {"malformed", 18'000'000'000'000'000'000ULL}},
                             10,
                             11,
                             12,
                             "0123456789ab",
                             HealthState::kDegraded,
                             "no input"};
  EXPECT_EQ(from_json<ServiceHealth>(to_json(health)), health);
}

TEST(IcdJson, AFieldMissingUnknownOrOfTheWrongKindIsNamed) {
  const json good = to_json(Track{});
  const auto error_of = [](const json& j) {
    try {
      (void)from_json<Track>(j);
    } catch (const JsonFormError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json j = good;
  j.erase("alt_m");
  EXPECT_EQ(error_of(j), "alt_m: missing");
  j = good;
  j["alt_ft"] = 1000;
  EXPECT_EQ(error_of(j), "unknown field \"alt_ft\"");
  j = good;
  j["lat_deg"] = "53.4";
  EXPECT_EQ(error_of(j), "lat_deg: is not a number");
  j = good;
  j["source"] = "SOURCE_MLAT";
  EXPECT_EQ(error_of(j), "source: \"SOURCE_MLAT\" is not a name of TrackSource");
  j = good;
  j["icao24"] = -1;
  EXPECT_EQ(error_of(j), "icao24: is not an integer from 0 to 4294967295");
  j = good;
  j["icao24"] = 4294967296ULL;
  EXPECT_EQ(error_of(j), "icao24: is not an integer from 0 to 4294967295");
  j = good;
  j["time_ns"] = 1.5;
  EXPECT_EQ(error_of(j), "time_ns: is not a 64-bit signed integer");
  j = good;
  j["time_ns"] = 18'000'000'000'000'000'000ULL;
  EXPECT_EQ(error_of(j), "time_ns: is not a 64-bit signed integer");
  EXPECT_EQ(error_of(json::array()), "is not a JSON object");
}

TEST(IcdJson, NestedFieldsAreNamedByTheirPath) {
  json plan = to_json(FlightPlan{"EIN12", "A320", {{"DUB", 1, 2}, {"BOMBI", 3, 4}}, 0, 0, 0, 0, 0});
  plan["route"][1]["lat_deg"] = nullptr;
  try {
    (void)from_json<FlightPlan>(plan);
    ADD_FAILURE() << "a null latitude was read";
  } catch (const JsonFormError& e) {
    EXPECT_STREQ(e.what(), "route[1].lat_deg: is not a number");
  }
  json advisory = to_json(Advisory{});
  advisory["ranked"] = json::array({to_json(resolution())});
  advisory["ranked"][0]["verified"] = 1;
  try {
    (void)from_json<Advisory>(advisory);
    ADD_FAILURE() << "a number was read as verified";
  } catch (const JsonFormError& e) {
    EXPECT_STREQ(e.what(), "ranked[0].verified: is not true or false");
  }
}

TEST(IcdNames, EveryEnumeratorNameReadsBack) {
  for (int i = 0; i <= static_cast<int>(CommandKind::kResume); ++i) {
    const auto k = static_cast<CommandKind>(i);
    EXPECT_EQ(from_idl_name<CommandKind>(idl_name(k)), k);
  }
  for (int i = 0; i <= static_cast<int>(Unverified::kNoIntent); ++i) {
    const auto u = static_cast<Unverified>(i);
    EXPECT_EQ(from_idl_name<Unverified>(idl_name(u)), u);
  }
  EXPECT_EQ(from_idl_name<TrackSource>("SOURCE_FUSED"), TrackSource::kFused);
  EXPECT_EQ(from_idl_name<HealthState>("HEALTH_DEGRADED"), HealthState::kDegraded);
  EXPECT_FALSE(from_idl_name<Basis>("BASIS_GUESS"));
  EXPECT_FALSE(from_idl_name<Category>(""));
}

}  // namespace
}  // namespace atc::icd
