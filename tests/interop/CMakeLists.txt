# Cyclone DDS 0.10 peer built from the same idl/atm.idl, and the Fast DDS <-> Cyclone tests.
find_package(CycloneDDS REQUIRED)

idlc_generate(TARGET atm_cyclone_types FILES ${ATM_IDL_FILE})
add_executable(atm_cyclone_peer cyclone_peer.c)
target_link_libraries(atm_cyclone_peer PRIVATE atm_cyclone_types CycloneDDS::ddsc)
# Warnings for our peer only (the idlc-generated atm.c is compiled into the same target).
set_source_files_properties(cyclone_peer.c PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic;-Wconversion")

add_executable(atm_interop_tests)
target_sources(atm_interop_tests PRIVATE
  ../dds/test_support.cpp
  interop_test.cpp)
target_include_directories(atm_interop_tests PRIVATE ../dds)
target_link_libraries(atm_interop_tests PRIVATE atm_dds atm_idl fastrtps atc_warnings GTest::gtest_main)
target_compile_definitions(atm_interop_tests PRIVATE
  ATC_TEST_DOMAIN_BASE=${ATC_TEST_DOMAIN_BASE}
  ATC_DDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/dds"
  ATC_CYCLONE_PEER_PATH="$<TARGET_FILE:atm_cyclone_peer>"
  ATC_SIM_PATH="$<TARGET_FILE:atc-sim>"
  ATC_CONTROLLER_PATH="$<TARGET_FILE:atc-controller>"
  ATC_ADVISOR_PATH="$<TARGET_FILE:atc-advisor>"
  ATC_GATEWAY_PATH="$<TARGET_FILE:atc-gateway>"
  ATC_SHARED_DIR="${ATC_SHARED_DIR}"
  ATC_MODEL_PATH="${PROJECT_SOURCE_DIR}/deploy/models/atc-dqn.bin")
add_dependencies(atm_interop_tests atm_cyclone_peer atc-sim atc-controller atc-advisor atc-gateway)
gtest_discover_tests(atm_interop_tests PROPERTIES LABELS integration FIXTURES_REQUIRED dds_shm
                     TIMEOUT 60 DISCOVERY_TIMEOUT 60)
