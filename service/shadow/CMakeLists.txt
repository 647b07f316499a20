# atm_shadow: the shadow evaluation's library (docs/ICD.md "Shadow report"): the ground truth
# of a recording's tracks, judged by the ICD's separation test alone, never by the service's own
# predictions, so it links neither atm_service nor atm_policy (tests/layering). atc-loop counts
# its flights' losses with the same ground truth.
add_library(atm_shadow STATIC src/alerts.cpp src/data_clock.cpp src/ground_truth.cpp
                              src/manoeuvres.cpp
                              src/recorded_traffic.cpp src/report_files.cpp src/shadow_report.cpp)
target_include_directories(atm_shadow PUBLIC include)
target_compile_features(atm_shadow PUBLIC cxx_std_20)
target_link_libraries(atm_shadow PUBLIC atm_recording atm_sim nlohmann_json::nlohmann_json
                      PRIVATE atm_common atc_warnings)

# atc-shadow: a thin main on atm_shadow (its configuration read with atm_service's reader).
atc_program(atc-shadow
  SOURCES main.cpp
  LINK atm_shadow atm_service nlohmann_json::nlohmann_json)
