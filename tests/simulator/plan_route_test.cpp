// A flight plan's route with a direct-to's turn point, and the intent back from it.
#include "atc/simulator/plan_route.hpp"

#include <gtest/gtest.h>

namespace atc::simulator {
namespace {

FlightIntent three_legs() {
  FlightIntent intent;
  intent.route = {{"WPA", {30.0, 112.0}},
                  {"WPB", {30.0, 113.0}},
                  {"WPC", {30.6, 113.6}},
                  {"WPD", {31.2, 114.2}}};
  intent.active_waypoint = 1;
  return intent;
}

TEST(PlanRoute, WithoutADirectLegThePlanShowsTheRouteAsItIs) {
  const FlightIntent intent = three_legs();
  const PlanRoute shown = plan_route(intent);
  EXPECT_EQ(shown.route.size(), 4U);
  EXPECT_EQ(shown.active_waypoint, 1U);
  FlightIntent back;
  back.direct_from = LatLon{1.0, 1.0};  // replaced, not kept
  set_route_from_plan(back, shown);
  EXPECT_FALSE(back.direct_from.has_value());
  EXPECT_EQ(back.route.size(), 4U);
  EXPECT_EQ(back.active_waypoint, 1U);
}

TEST(PlanRoute, ADirectLegShowsItsTurnPointBeforeTheFixAndComesBack) {
  FlightIntent intent = three_legs();
  intent.active_waypoint = 2;  // direct WPC from 30N 112.5E
  intent.direct_from = LatLon{30.0, 112.5};
  const PlanRoute shown = plan_route(intent);
  ASSERT_EQ(shown.route.size(), 5U);
  EXPECT_EQ(shown.active_waypoint, 3U);
  EXPECT_EQ(shown.route[2].name, "T-P");
  EXPECT_DOUBLE_EQ(shown.route[2].position.lon_deg, 112.5);
  EXPECT_EQ(shown.route[3].name, "WPC");

  FlightIntent back;
  set_route_from_plan(back, shown);
  ASSERT_TRUE(back.direct_from.has_value());
  EXPECT_DOUBLE_EQ(back.direct_from->lon_deg, 112.5);
  EXPECT_EQ(back.active_waypoint, 2U);
  ASSERT_EQ(back.route.size(), 4U);
  EXPECT_EQ(back.route[2].name, "WPC");
}

TEST(PlanRoute, ATurnPointElsewhereIsAnOrdinaryPointOfTheRoute) {
  PlanRoute plan{{{"T-P", {30.0, 112.0}}, {"WPB", {30.0, 113.0}}, {"WPC", {30.6, 113.6}}}, 2};
  FlightIntent intent;
  set_route_from_plan(intent, plan);  // the leg to WPC starts at WPB, not at the "T-P"
  EXPECT_FALSE(intent.direct_from.has_value());
  EXPECT_EQ(intent.route.size(), 3U);
  EXPECT_EQ(intent.active_waypoint, 2U);
}

}  // namespace
}  // namespace atc::simulator
