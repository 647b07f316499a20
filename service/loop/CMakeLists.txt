# atc-loop: the whole system in its loop on scenarios, its losses classed.

# --- atc_loop_core: the losses of separation of a flight and their classes, the advice each
# conflict got, the service's prediction of each cleared aircraft against its flight (pure; the
# tests link it).
add_library(atc_loop_core STATIC loss_classes.cpp advice_summary.cpp cleared_prediction.cpp)
target_include_directories(atc_loop_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(atc_loop_core PUBLIC cxx_std_20)
target_link_libraries(atc_loop_core PUBLIC atm_shadow atm_sim atm_service atm_common
                      nlohmann_json::nlohmann_json PRIVATE atc_warnings)
# --- end atc_loop_core

# --- atc-loop: the program (main.cpp thin; loop_run.cpp the run; loop_dds.cpp what it hears).
atc_program(atc-loop
  SOURCES main.cpp loop_run.cpp loop_dds.cpp sim_stream.cpp
  LINK atc_loop_core atm_dds nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(atc-loop atc-sim atc-advisor atc-controller atc-record)
# --- end atc-loop
