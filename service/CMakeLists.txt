# The advisory service and the tools around it.

# --- atm_service: the daemon's logic, without DDS (the programs convert at their edge).
add_library(atm_service STATIC)
target_include_directories(atm_service PUBLIC include)
target_sources(atm_service PRIVATE
  src/advisor_config.cpp
  src/advisory_engine.cpp
  src/advisory_stability.cpp
  src/alpha_beta_filter.cpp
  src/clearance_scheduler.cpp
  src/conflict_book.cpp
  src/conflict_monitor.cpp
  src/phraseology.cpp
  src/resolution_advisor.cpp
  src/search_job.cpp
  src/search_worker.cpp
  src/service_health.cpp
  src/swept_region.cpp
  src/track_picture.cpp
  src/track_prediction.cpp)
target_link_libraries(atm_service PUBLIC atm_sim atm_policy atm_dds nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE atm_common atc_warnings tomlplusplus::tomlplusplus)
# --- end atm_service

# --- atc-echo: prints any ICD topic as JSON lines (main.cpp thin; echo_json.cpp the one file
# that includes the generated types).
add_executable(atc-echo)
target_sources(atc-echo PRIVATE
  echo/main.cpp
  echo/echo_json.cpp)
target_link_libraries(atc-echo PRIVATE atm_dds atc_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(atc-echo PRIVATE ATC_VERSION="${PROJECT_VERSION}")
target_link_libraries(atc-echo PRIVATE atc_git_revision)
# GCC 12 reports a false -Wnull-dereference inside CLI11's inlined string splitting.
set_source_files_properties(echo/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# --- end atc-echo

# --- atc-controller: a scripted controller that clears verified advice after a delay (main.cpp
# thin; controller_dds.cpp the one file that includes the generated types).
add_executable(atc-controller)
target_sources(atc-controller PRIVATE
  controller/main.cpp
  controller/controller_dds.cpp)
target_include_directories(atc-controller PRIVATE edge)
target_link_libraries(atc-controller PRIVATE atm_service atm_dds atc_warnings CLI11::CLI11
                      atc_git_revision)
target_compile_definitions(atc-controller PRIVATE ATC_VERSION="${PROJECT_VERSION}")
# GCC 12 reports a false -Wnull-dereference inside CLI11's inlined string splitting.
set_source_files_properties(controller/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# --- end atc-controller

# --- atc-advisor: the daemon (main.cpp thin; advisor_loop.cpp its loop; advisor_dds.cpp the one
# file that includes the generated types).
add_executable(atc-advisor)
target_sources(atc-advisor PRIVATE
  advisor/main.cpp
  advisor/advisor_loop.cpp
  advisor/advisor_dds.cpp)
target_include_directories(atc-advisor PRIVATE edge)
target_link_libraries(atc-advisor PRIVATE atm_service atm_dds atc_warnings CLI11::CLI11
                      atc_git_revision)
target_compile_definitions(atc-advisor PRIVATE ATC_VERSION="${PROJECT_VERSION}")
# GCC 12 reports a false -Wnull-dereference inside CLI11's inlined string splitting.
set_source_files_properties(advisor/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# --- end atc-advisor

# --- atc-latency: sample-to-advisory latency over real DDS under load (main.cpp thin; the
# traffic and the bookkeeping in atc_latency_core, which the tests link; latency_dds.cpp the one
# file that includes the generated types; tracks and plans go out through atm_traffic_dds).
add_library(atc_latency_core STATIC
  latency/load_traffic.cpp
  latency/latency_record.cpp)
target_include_directories(atc_latency_core PUBLIC latency)
target_link_libraries(atc_latency_core PUBLIC atm_sim atm_traffic_dds PRIVATE atm_common atc_warnings)
add_executable(atc-latency)
target_sources(atc-latency PRIVATE
  latency/main.cpp
  latency/advisor_process.cpp
  latency/latency_dds.cpp)
target_link_libraries(atc-latency PRIVATE atc_latency_core atm_traffic_dds atm_dds atc_warnings
                      CLI11::CLI11 nlohmann_json::nlohmann_json atc_git_revision)
target_compile_definitions(atc-latency PRIVATE ATC_VERSION="${PROJECT_VERSION}")
add_dependencies(atc-latency atc-advisor)
# GCC 12 reports a false -Wnull-dereference inside CLI11's inlined string splitting.
set_source_files_properties(latency/main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# --- end atc-latency
add_subdirectory(loop)
