# atm_shadow: the shadow evaluation's library (docs/ICD.md "Shadow report"): the ground truth
# of a recording's tracks, judged by the ICD's separation test alone, never by the service's own
# predictions, so it links neither atm_service nor atm_policy (tests/layering). atc-loop counts
# its flights' losses with the same ground truth.
add_library(atm_shadow STATIC src/alerts.cpp src/data_clock.cpp src/ground_truth.cpp
                              src/manoeuvres.cpp src/nuisance_cause.cpp
                              src/recorded_traffic.cpp src/report_files.cpp src/report_html.cpp
                              src/shadow_report.cpp src/shifted_conflicts.cpp src/time_shift.cpp)
target_include_directories(atm_shadow PUBLIC include)
target_compile_features(atm_shadow PUBLIC cxx_std_20)
target_link_libraries(atm_shadow PUBLIC atm_recording atm_sim nlohmann_json::nlohmann_json
                      PRIVATE atm_common atc_warnings)

# atc-shadow: a thin main on atm_shadow (its configuration read with atm_service's reader);
# shadow_run.cpp runs the programs of `run`, which it needs built beside it.
atc_program(atc-shadow
  SOURCES main.cpp shadow_run.cpp
  LINK atm_shadow atm_service atm_dds nlohmann_json::nlohmann_json)
add_dependencies(atc-shadow atc-gateway atc-record atc-replay atc-advisor)
