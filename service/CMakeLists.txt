# The advisory service and the tools around it.

# --- atm_service: the daemon's logic on the plain ICD types, without DDS (the programs read and
# write the topics).
add_library(atm_service STATIC)
target_include_directories(atm_service PUBLIC include)
target_sources(atm_service PRIVATE
  src/advice_publication.cpp
  src/advice_scheduler.cpp
  src/advice_searches.cpp
  src/advisor_config.cpp
  src/advisor_config_sources.cpp
  src/advisory_engine.cpp
  src/advisory_ledger.cpp
  src/advisory_stability.cpp
  src/advisory_update.cpp
  src/aircraft_type_table.cpp
  src/alpha_beta_filter.cpp
  src/clearance_scheduler.cpp
  src/conflict_book.cpp
  src/conflict_monitor.cpp
  src/engine_settings.cpp
  src/first_resolution_keeper.cpp
  src/intent_book.cpp
  src/joint_verification.cpp
  src/phraseology.cpp
  src/prediction_scheduler.cpp
  src/resolution_advisor.cpp
  src/resolution_search.cpp
  src/search_job.cpp
  src/search_worker.cpp
  src/service_health.cpp
  src/swept_region.cpp
  src/track_picture.cpp
  src/track_prediction.cpp
  src/what_if_world.cpp)
target_link_libraries(atm_service PUBLIC atm_icd atm_sim atm_policy nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE atm_common atc_warnings tomlplusplus::tomlplusplus)
# --- end atm_service

# --- atc-echo: prints any ICD topic as JSON lines (main.cpp thin; echo_json.cpp its reading).
atc_program(atc-echo
  SOURCES echo/main.cpp echo/echo_json.cpp
  LINK atm_dds nlohmann_json::nlohmann_json)
# --- end atc-echo

# --- atc-controller: a scripted controller that clears verified advice after a delay (main.cpp
# thin; controller_dds.cpp its DDS edge and loop).
atc_program(atc-controller
  SOURCES controller/main.cpp controller/controller_dds.cpp
  LINK atm_service atm_dds)
# --- end atc-controller

# --- atc-advisor: the daemon (main.cpp thin; advisor_loop.cpp its loop; advisor_dds.cpp its DDS
# edge).
atc_program(atc-advisor
  SOURCES advisor/main.cpp advisor/advisor_loop.cpp advisor/advisor_dds.cpp
  LINK atm_service atm_dds)
# --- end atc-advisor

# --- atc-latency: sample-to-advisory latency over real DDS under load (main.cpp thin, the run in
# latency_run.cpp; the traffic and the bookkeeping in atc_latency_core, which the tests link;
# latency_dds.cpp its listening side; tracks and plans go out through dds::TrafficDds).
add_library(atc_latency_core STATIC
  latency/load_traffic.cpp
  latency/latency_record.cpp)
target_include_directories(atc_latency_core PUBLIC latency)
target_link_libraries(atc_latency_core PUBLIC atm_sim atm_icd PRIVATE atm_common atc_warnings)
atc_program(atc-latency
  SOURCES latency/main.cpp latency/latency_run.cpp latency/advisor_process.cpp
          latency/latency_dds.cpp
  LINK atc_latency_core atm_dds nlohmann_json::nlohmann_json)
add_dependencies(atc-latency atc-advisor)
# --- end atc-latency
add_subdirectory(surveillance)
add_subdirectory(gateway)
add_subdirectory(shadow)
add_subdirectory(loop)
add_subdirectory(record)
