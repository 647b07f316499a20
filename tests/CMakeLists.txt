# Test suites: one GoogleTest executable per library, integration tests, benchmarks (not tests).
include(GoogleTest)

# Per-run base for DDS domain ids, so that two test runs on one machine cannot hear each other.
if(DEFINED ENV{ATC_TEST_DOMAIN_BASE})
  set(ATC_TEST_DOMAIN_BASE $ENV{ATC_TEST_DOMAIN_BASE})
else()
  string(RANDOM LENGTH 2 ALPHABET 0123456789 _rand)
  # 1, 74, 147: each run owns 73 ids (offsets 0..72), all <= 219, above the default domain 0
  # (make demo's) and below the ids atc-loop and atc-shadow take by default (221..231).
  math(EXPR ATC_TEST_DOMAIN_BASE "(${_rand} % 3) * 73 + 1")
endif()
set(ATC_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)

add_executable(atm_common_tests
  common/config_keys_test.cpp
  common/quantile_test.cpp
  common/input_error_test.cpp
  common/log_test.cpp
  common/program_test.cpp)
target_link_libraries(atm_common_tests PRIVATE atm_common atm_program CLI11::CLI11 atc_warnings
                      GTest::gtest_main)
atc_cli11_sources(common/program_test.cpp common/log_test.cpp)
gtest_discover_tests(atm_common_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The layers (docs/ARCHITECTURE.md, label layering): what each library links as CMake has it
# (written at generation), and the includes of the sources; the rules are in the script.
set(ATC_LAYERED_LIBRARIES atm_common atm_program atm_icd atm_sim atm_policy atm_training atm_idl
    atm_dds atm_service atm_surveillance atm_recording atm_shadow)
set(ATC_LAYER_LINKS "")
foreach(library IN LISTS ATC_LAYERED_LIBRARIES)
  string(APPEND ATC_LAYER_LINKS "${library}: $<TARGET_PROPERTY:${library},LINK_LIBRARIES>;"
         "$<TARGET_PROPERTY:${library},INTERFACE_LINK_LIBRARIES>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layering/links.txt CONTENT "${ATC_LAYER_LINKS}")
add_test(NAME layering
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/layering/layering_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/layering/links.txt)
set_tests_properties(layering PROPERTIES LABELS layering TIMEOUT 60)

add_executable(atm_sim_tests)
target_link_libraries(atm_sim_tests PRIVATE atm_sim atc_warnings GTest::gtest_main)
target_compile_definitions(atm_sim_tests PRIVATE ATC_SHARED_DIR="${ATC_SHARED_DIR}"
                           ATC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# World.
target_sources(atm_sim_tests PRIVATE
  simulator/geodesy_test.cpp)

# Scenario files.
target_sources(atm_sim_tests PRIVATE
  simulator/scenario_file_test.cpp)

# Flight model.
target_sources(atm_sim_tests PRIVATE
  simulator/isa_test.cpp
  simulator/newton_lu_solver_test.cpp
  simulator/flight_model_test.cpp
  simulator/atc_command_test.cpp)
# The Newton solver is the library's own (simulator/src), tested through SUNDIALS' interface.
target_include_directories(atm_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/simulator/src)
target_link_libraries(atm_sim_tests PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense)

# Scenarios, prediction and the separation check.
target_sources(atm_sim_tests PRIVATE
  simulator/scenario_generator_test.cpp
  simulator/scenario_flight_test.cpp
  simulator/clearance_flown_test.cpp
  simulator/plan_route_test.cpp
  simulator/trajectory_predictor_test.cpp)

# Route network.
target_sources(atm_sim_tests PRIVATE
  simulator/route_network_test.cpp)

# Conflict detection.
target_sources(atm_sim_tests PRIVATE
  simulator/conflict_detection_test.cpp
  simulator/state_detection_test.cpp)

gtest_discover_tests(atm_sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Detection benchmarks (Google Benchmark; not a ctest test).
add_executable(atm_sim_bench bench/detection_bench.cpp)
target_link_libraries(atm_sim_bench PRIVATE atm_sim atc_warnings benchmark::benchmark_main)

# Decision-time benchmarks of the policy (Google Benchmark; not a ctest test).
add_executable(atm_policy_bench bench/policy_bench.cpp)
target_link_libraries(atm_policy_bench PRIVATE atm_policy atc_warnings benchmark::benchmark_main)

# One command verified as the service verifies it (Google Benchmark; not a ctest test).
add_executable(atm_verification_bench bench/verification_bench.cpp)
target_link_libraries(atm_verification_bench PRIVATE atm_service atc_warnings
                      benchmark::benchmark_main)
target_compile_definitions(atm_verification_bench PRIVATE
                           ATC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# Over loopback with the real programs (programs with a --json report; not ctest tests): an
# ASTERIX datagram to the gateway's track, and atc-record under load. They take --domain.
add_executable(atm_gateway_latency_bench bench/gateway_latency_bench.cpp dds/test_support.cpp)
add_executable(atm_record_bench bench/record_bench.cpp dds/test_support.cpp)
target_link_libraries(atm_gateway_latency_bench PRIVATE atm_surveillance atm_dds CLI11::CLI11
                      nlohmann_json::nlohmann_json atc_warnings)
target_link_libraries(atm_record_bench PRIVATE atm_recording atm_dds CLI11::CLI11
                      nlohmann_json::nlohmann_json atc_warnings)
atc_cli11_sources(bench/gateway_latency_bench.cpp bench/record_bench.cpp)
foreach(bench atm_gateway_latency_bench atm_record_bench)
  target_include_directories(${bench} PRIVATE dds)
  target_compile_definitions(${bench} PRIVATE ATC_TEST_DOMAIN_BASE=${ATC_TEST_DOMAIN_BASE}
                             ATC_DDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/dds")
endforeach()

# --- DDS layer (atm_dds), atc-echo and Cyclone DDS interoperability: integration tests on
# loopback, each on its own domain id ATC_TEST_DOMAIN_BASE + offset (tests/dds/test_support.hpp).
# Fixture `dds_shm`: stale Fast DDS shared-memory files are removed before and after; every
# DDS test sets FIXTURES_REQUIRED dds_shm.
add_test(NAME dds_shm_clean_before COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_shm_clean.sh)
add_test(NAME dds_shm_clean_after COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_shm_clean.sh)
set_tests_properties(dds_shm_clean_before PROPERTIES FIXTURES_SETUP dds_shm LABELS integration)
set_tests_properties(dds_shm_clean_after PROPERTIES FIXTURES_CLEANUP dds_shm LABELS integration)

add_executable(atm_dds_tests)
target_sources(atm_dds_tests PRIVATE
  dds/test_support.cpp
  dds/config_test.cpp
  dds/roundtrip_test.cpp
  dds/codec_test.cpp
  dds/instances_test.cpp
  dds/bounds_test.cpp
  dds/end_instance_test.cpp
  dds/echo_test.cpp
  dds/sim_run_test.cpp
  dds/controller_test.cpp
  dds/advisor_test.cpp
  dds/advisor_input_test.cpp
  dds/too_long_test.cpp
  dds/advisor_restart_test.cpp
  dds/gateway_asterix_test.cpp
  dds/gateway_emit_test.cpp
  dds/gateway_fusion_test.cpp
  dds/gateway_test.cpp
  dds/progress_pacer_test.cpp
  dds/private_domain_test.cpp
  dds/record_replay_test.cpp
  support/pcap_file.cpp)
target_link_libraries(atm_dds_tests PRIVATE atm_dds atm_idl atm_surveillance atm_recording fastrtps
                      atc_warnings
                      GTest::gtest_main
                      nlohmann_json::nlohmann_json)
# The converters' own header (tests/dds/codec_test.cpp checks them both ways).
target_include_directories(atm_dds_tests PRIVATE ${PROJECT_SOURCE_DIR}/idl/src support)
target_compile_definitions(atm_dds_tests PRIVATE
  ATC_TEST_DOMAIN_BASE=${ATC_TEST_DOMAIN_BASE}
  ATC_DDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/dds"
  ATC_ECHO_PATH="$<TARGET_FILE:atc-echo>"
  ATC_SIM_PATH="$<TARGET_FILE:atc-sim>"
  ATC_CONTROLLER_PATH="$<TARGET_FILE:atc-controller>"
  ATC_ADVISOR_PATH="$<TARGET_FILE:atc-advisor>"
  ATC_GATEWAY_PATH="$<TARGET_FILE:atc-gateway>"
  ATC_RECORD_PATH="$<TARGET_FILE:atc-record>"
  ATC_REPLAY_PATH="$<TARGET_FILE:atc-replay>"
  ATC_SHARED_DIR="${ATC_SHARED_DIR}"
  ATC_MODEL_PATH="${PROJECT_SOURCE_DIR}/deploy/models/atc-dqn.bin")
add_dependencies(atm_dds_tests atc-echo atc-sim atc-controller atc-advisor atc-gateway atc-record
                 atc-replay)
gtest_discover_tests(atm_dds_tests PROPERTIES LABELS integration FIXTURES_REQUIRED dds_shm
                     TIMEOUT 60 DISCOVERY_TIMEOUT 60)
add_subdirectory(interop)
# --- end DDS

# Programs on bad input: exit code 2 and a message naming the line and the key.
add_test(NAME atc_sim_bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_input_test.sh
                                        $<TARGET_FILE:atc-sim>)
set_tests_properties(atc_sim_bad_input PROPERTIES LABELS integration TIMEOUT 60)

# The sources follow .clang-format.
add_test(NAME format_check COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES LABELS format TIMEOUT 120)

# clang-tidy on the files the change touches (its own label: a full run is too slow for CI).
add_test(NAME tidy_changed COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tidy_changed.sh
                                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(tidy_changed PROPERTIES LABELS tidy TIMEOUT 900 SKIP_RETURN_CODE 77)

# atc-sim scenarios: the --stats --json report, the written file, scenarios on real airways.
add_test(NAME atc_sim_scenarios_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/scenarios_cli_test.sh
                                            $<TARGET_FILE:atc-sim> ${ATC_SHARED_DIR})
set_tests_properties(atc_sim_scenarios_cli PROPERTIES LABELS integration TIMEOUT 120)

# Policy library (trainer/atm_policy).
add_executable(atm_policy_tests)
# Checksums and the model file.
target_sources(atm_policy_tests PRIVATE
  policy/model_file_test.cpp
  policy/checksums_test.cpp)
target_sources(atm_policy_tests PRIVATE
  policy/action_table_test.cpp
  policy/grid_encoder_test.cpp
  policy/relative_encoder_test.cpp
  policy/set_q_network_test.cpp
  policy/q_network_test.cpp
  policy/policy_test.cpp
  policy/gradient_check_test.cpp
  policy/resolution_search_test.cpp)
target_link_libraries(atm_policy_tests PRIVATE atm_policy atc_warnings GTest::gtest_main)

# Training code (trainer/atm_training).
add_executable(atm_training_tests)
target_sources(atm_training_tests PRIVATE
  trainer/reward_test.cpp
  trainer/optimisation_test.cpp
  trainer/replay_buffer_test.cpp
  trainer/training_config_test.cpp
  trainer/conflict_environment_test.cpp
  trainer/dqn_learner_test.cpp
  trainer/scenario_pool_test.cpp
  trainer/start_labels_test.cpp
  trainer/start_label_learner_test.cpp)
target_link_libraries(atm_training_tests PRIVATE atm_training atc_warnings GTest::gtest_main)
target_compile_definitions(atm_training_tests PRIVATE
  ATC_PROFILES_DIR="${PROJECT_SOURCE_DIR}/trainer/profiles")
gtest_discover_tests(atm_training_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(atm_policy_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The service's logic (service/atm_service).
add_executable(atm_service_tests)
target_sources(atm_service_tests PRIVATE
  service/advisor_config_test.cpp
  service/aircraft_type_table_test.cpp
  service/advisory_engine_test.cpp
  service/advisory_stability_test.cpp
  service/alpha_beta_filter_test.cpp
  service/clearance_scheduler_test.cpp
  service/conflict_book_test.cpp
  service/conflict_monitor_test.cpp
  service/phraseology_test.cpp
  service/resolution_advisor_test.cpp
  service/service_health_test.cpp
  service/track_picture_test.cpp
  service/track_prediction_test.cpp)
target_link_libraries(atm_service_tests PRIVATE atm_service atc_warnings GTest::gtest_main
                      tomlplusplus::tomlplusplus)
target_compile_definitions(atm_service_tests PRIVATE ATC_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atm_service_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The surveillance codecs and trackers (service/surveillance, atm_surveillance), on the real
# captures in ../shared/realdata where present.
add_executable(atm_surveillance_tests
  surveillance/asterix_capture_test.cpp
  surveillance/asterix_encoder_test.cpp
  surveillance/asterix_feed_test.cpp
  surveillance/asterix_record_test.cpp
  surveillance/opensky_file_test.cpp
  support/pcap_file.cpp
  surveillance/receiver_clock_test.cpp
  surveillance/sample_interval_test.cpp
  surveillance/sbs_message_test.cpp
  surveillance/sbs_tracker_test.cpp
  surveillance/stereographic_test.cpp
  surveillance/track_fusion_test.cpp)
target_link_libraries(atm_surveillance_tests PRIVATE atm_surveillance atm_common atc_warnings
                      nlohmann_json::nlohmann_json ZLIB::ZLIB
                      GTest::gtest_main)
target_include_directories(atm_surveillance_tests PRIVATE support)
target_compile_definitions(atm_surveillance_tests PRIVATE ATC_SHARED_DIR="${ATC_SHARED_DIR}")
gtest_discover_tests(atm_surveillance_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The ICD's plain types (idl/icd, atm_icd): their JSON form read back, UTC times.
add_executable(atm_icd_tests icd/json_test.cpp icd/utc_time_test.cpp)
target_link_libraries(atm_icd_tests PRIVATE atm_icd atc_warnings GTest::gtest_main)
gtest_discover_tests(atm_icd_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The SQLite recording (service/record, atm_recording).
add_executable(atm_recording_tests recording/recording_test.cpp)
target_link_libraries(atm_recording_tests PRIVATE atm_recording SQLite::SQLite3 atc_warnings
                      GTest::gtest_main)
gtest_discover_tests(atm_recording_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The codecs under libFuzzer (tests/fuzz, a clang build tree of its own; label fuzz): a short,
# fixed number of inputs each, seeded with the real captures; skipped where clang is absent.
add_test(NAME fuzz_sbs_line
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/fuzz sbs_line_fuzz 20000
                 ${ATC_SHARED_DIR}/realdata/sbs1/adsb202201082242_kansai_japan.csv
                 ${ATC_SHARED_DIR}/realdata/sbs1/node-sbs1_msgs_lax_2013.txt
                 ${ATC_SHARED_DIR}/realdata/dump1090/modes1.sbs)
add_test(NAME fuzz_asterix_block
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/fuzz asterix_block_fuzz 20000
                 ${ATC_SHARED_DIR}/realdata/asterix/cat021ed2.1.bin
                 ${ATC_SHARED_DIR}/realdata/asterix/cat062ed1.12.bin
                 ${ATC_SHARED_DIR}/realdata/asterix_croatiacontrol/cat062cat065.raw
                 ${ATC_SHARED_DIR}/realdata/asterix_croatiacontrol/cat048.raw
                 ${ATC_SHARED_DIR}/realdata/asterix_croatiacontrol/cat21_re.ast)
add_test(NAME fuzz_pcap
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/fuzz pcap_fuzz 20000
                 ${ATC_SHARED_DIR}/realdata/asterix/cat021ed2.1.pcap
                 ${ATC_SHARED_DIR}/realdata/asterix/handmade_cat021_cat062.pcap
                 ${ATC_SHARED_DIR}/realdata/asterix_croatiacontrol/cat_062_065.pcap)
# The fuzz targets share one build tree: run them one after another.
set_tests_properties(fuzz_sbs_line fuzz_asterix_block fuzz_pcap PROPERTIES LABELS fuzz
                     SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK fuzz_tree)

# atc-latency: its traffic and bookkeeping (atc_latency_core); the program on the command line
# and in a short real run on its own domain.
add_executable(atc_latency_tests)
target_sources(atc_latency_tests PRIVATE
  service/load_traffic_test.cpp
  service/latency_record_test.cpp)
target_link_libraries(atc_latency_tests PRIVATE atc_latency_core atm_sim atc_warnings
                      GTest::gtest_main)
gtest_discover_tests(atc_latency_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
math(EXPR ATC_LATENCY_TEST_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 23")  # kLatency in test_support.hpp
add_test(NAME atc_latency_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/latency_cli_test.sh
                                      $<TARGET_FILE:atc-latency> ${PROJECT_SOURCE_DIR}
                                      ${ATC_LATENCY_TEST_DOMAIN})
set_tests_properties(atc_latency_cli PROPERTIES LABELS integration TIMEOUT 90
                     FIXTURES_REQUIRED dds_shm)

# `cmake --install` into a staging root: the programs, the configuration, the profiles found,
# the systemd unit verified.
math(EXPR ATC_INSTALL_TEST_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 27")  # kInstalled in test_support.hpp
add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/install_test.sh
                              ${PROJECT_BINARY_DIR} ${ATC_BIN_DIR} ${ATC_DATA_DIR}
                              ${ATC_SYSCONF_DIR} ${ATC_UNIT_DIR} ${ATC_INSTALL_TEST_DOMAIN})
set_tests_properties(install PROPERTIES LABELS integration TIMEOUT 120 FIXTURES_REQUIRED dds_shm)

# atc-advisor: --check-config of the shipped configuration; bad configuration, garbage model.
add_test(NAME atc_advisor_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/advisor_cli_test.sh
                                      $<TARGET_FILE:atc-advisor> ${PROJECT_SOURCE_DIR})
set_tests_properties(atc_advisor_cli PROPERTIES LABELS integration TIMEOUT 60)

# atc-train: usage errors, a small run's outputs, the same model bit for bit from the same seed.
add_test(NAME atc_train_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/train_cli_test.sh
                                    $<TARGET_FILE:atc-train>)
set_tests_properties(atc_train_cli PROPERTIES LABELS integration TIMEOUT 180)

# Evaluation (trainer/atm_training): the deciders, the report, atc-eval's refusal of a
# model's training pool (the test runs the program).
add_executable(atm_evaluation_tests)
target_sources(atm_evaluation_tests PRIVATE
  trainer/baselines_test.cpp
  trainer/evaluation_test.cpp)
target_link_libraries(atm_evaluation_tests PRIVATE atm_training atc_warnings GTest::gtest_main)
target_compile_definitions(atm_evaluation_tests PRIVATE ATC_EVAL_PATH="$<TARGET_FILE:atc-eval>")
add_dependencies(atm_evaluation_tests atc-eval)
gtest_discover_tests(atm_evaluation_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# atc-eval: --help, --version, bad flags, a --json report, a missing or broken model file.
add_test(NAME atc_eval_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/eval_cli_test.sh
                                   $<TARGET_FILE:atc-eval>)
set_tests_properties(atc_eval_cli PROPERTIES LABELS integration TIMEOUT 120)

# atc-label: --help, --version, bad flags and files, a generated pool's and a file's labels.
add_test(NAME atc_label_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/label_cli_test.sh
                                    $<TARGET_FILE:atc-label> $<TARGET_FILE:atc-sim>)
set_tests_properties(atc_label_cli PROPERTIES LABELS integration TIMEOUT 120)

add_test(NAME atc_gateway_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/gateway_cli_test.sh
                                      $<TARGET_FILE:atc-gateway> ${PROJECT_SOURCE_DIR})
set_tests_properties(atc_gateway_cli PROPERTIES LABELS integration TIMEOUT 120)

# trainer/reproduce.sh's figures and summary from real (small) atc-eval and atc-train outputs.
add_test(NAME reproduce_plots COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/reproduce_plots_test.sh
                                      $<TARGET_FILE:atc-eval> $<TARGET_FILE:atc-train> ${PROJECT_SOURCE_DIR})
set_tests_properties(reproduce_plots PROPERTIES LABELS integration TIMEOUT 120)

# The shadow evaluation (service/shadow, atm_shadow): the ground truth's losses of separation.
add_executable(atm_shadow_tests shadow/alerts_test.cpp shadow/ground_truth_test.cpp
                                shadow/manoeuvres_test.cpp shadow/nuisance_cause_test.cpp
                                shadow/recorded_traffic_test.cpp
                                shadow/report_html_test.cpp
                                shadow/swiss_day_test.cpp shadow/time_shift_test.cpp)
target_link_libraries(atm_shadow_tests PRIVATE atm_shadow atm_recording atm_surveillance atm_sim
                      atc_warnings tomlplusplus::tomlplusplus GTest::gtest_main)
target_include_directories(atm_shadow_tests PRIVATE support)
target_compile_definitions(atm_shadow_tests PRIVATE ATC_SHARED_DIR="${ATC_SHARED_DIR}"
                           ATC_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atm_shadow_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

math(EXPR ATC_SHADOW_CLI_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 58")  # kShadowCli in test_support.hpp
add_test(NAME atc_shadow_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/shadow_cli_test.sh
                                     $<TARGET_FILE:atc-shadow> ${PROJECT_SOURCE_DIR}
                                     ${ATC_SHADOW_CLI_DOMAIN})
set_tests_properties(atc_shadow_cli PROPERTIES LABELS integration TIMEOUT 60)

# atc-shadow run on an hour of the real Swiss day: the programs on loopback, nothing lost, the
# report's invariants (skipped without ../shared/realdata).
math(EXPR ATC_SHADOW_RUN_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 57")  # kShadowRun in test_support.hpp
add_executable(atc_shadow_run_tests shadow/shadow_run_test.cpp)
target_link_libraries(atc_shadow_run_tests PRIVATE atm_shadow atm_recording atm_program atm_sim
                      atc_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(atc_shadow_run_tests PRIVATE ATC_SHARED_DIR="${ATC_SHARED_DIR}"
                           ATC_PROJECT_DIR="${PROJECT_SOURCE_DIR}"
                           ATC_SHADOW_PROGRAM="$<TARGET_FILE:atc-shadow>"
                           ATC_SHADOW_DOMAIN=${ATC_SHADOW_RUN_DOMAIN})
add_dependencies(atc_shadow_run_tests atc-shadow)
gtest_discover_tests(atc_shadow_run_tests PROPERTIES LABELS integration TIMEOUT 400
                     DISCOVERY_TIMEOUT 60)

# report.html in a real browser (Debian's headless Chromium): drawn without a console message,
# the rendered marker set, a screenshot taken; the pages are written by atm_shadow_tests.
add_test(NAME report_html_browser
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/shadow/report_html_browser_test.sh
                 $<TARGET_FILE:atm_shadow_tests>)
set_tests_properties(report_html_browser PROPERTIES LABELS integration TIMEOUT 180)

# atc-loop: losses of separation on the grid, classed against the baseline (atc_loop_core).
add_executable(atc_loop_tests)
target_sources(atc_loop_tests PRIVATE
  service/loss_classes_test.cpp
  service/advice_summary_test.cpp
  service/cleared_prediction_test.cpp)
target_link_libraries(atc_loop_tests PRIVATE atc_loop_core atm_sim atc_warnings GTest::gtest_main)
target_include_directories(atc_loop_tests PRIVATE support)
gtest_discover_tests(atc_loop_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# atc-loop: usage errors, and two scenarios flown in the loop on the test's own domain.
math(EXPR ATC_LOOP_TEST_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 30")  # kLoop in test_support.hpp
add_test(NAME atc_loop_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/loop_cli_test.sh
                                   $<TARGET_FILE:atc-loop> ${PROJECT_SOURCE_DIR}
                                   ${ATC_LOOP_TEST_DOMAIN})
set_tests_properties(atc_loop_cli PROPERTIES LABELS integration TIMEOUT 180
                     FIXTURES_REQUIRED dds_shm)

# The service safe in its own loop: no induced or unresolved loss on seeded plausible scenarios
# (one with both adjacent levels blocked), the same classes on two runs.
math(EXPR ATC_LOOP_SAFETY_TEST_DOMAIN "${ATC_TEST_DOMAIN_BASE} + 32")  # kLoopSafety
add_test(NAME atc_loop_safety COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/programs/loop_safety_test.sh
                                      $<TARGET_FILE:atc-loop> $<TARGET_FILE:atc-sim>
                                      ${PROJECT_SOURCE_DIR} ${ATC_LOOP_SAFETY_TEST_DOMAIN})
# About 150 s alone; twice that beside other loops (a background atc-loop run, ctest -j2).
set_tests_properties(atc_loop_safety PROPERTIES LABELS integration TIMEOUT 600
                     FIXTURES_REQUIRED dds_shm)
