# Test suites: one GoogleTest executable per library, integration tests, benchmarks (not tests).
include(GoogleTest)

# Per-run base for DDS domain ids, so that two test runs on one machine cannot hear each other.
if(DEFINED ENV{ATC_TEST_DOMAIN_BASE})
  set(ATC_TEST_DOMAIN_BASE $ENV{ATC_TEST_DOMAIN_BASE})
else()
  string(RANDOM LENGTH 2 ALPHABET 0123456789 _rand)
  math(EXPR ATC_TEST_DOMAIN_BASE "(${_rand} % 20) * 10 + 10")
endif()
set(ATC_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)

add_executable(atm_sim_tests)
target_link_libraries(atm_sim_tests PRIVATE atm_sim atc_warnings GTest::gtest_main)
target_compile_definitions(atm_sim_tests PRIVATE ATC_SHARED_DIR="${ATC_SHARED_DIR}")

# World.
target_sources(atm_sim_tests PRIVATE
  simulator/geodesy_test.cpp)

gtest_discover_tests(atm_sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
