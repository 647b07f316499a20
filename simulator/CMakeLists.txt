# atm_sim: the world model (no DDS); atc-sim: the program that flies and publishes traffic.

# The aircraft performance table is compiled into the library so that no program depends on
# finding a data file at run time.
set(ATC_PERFORMANCE_CSV ${CMAKE_CURRENT_SOURCE_DIR}/data/aircraft_performance.csv)
set(ATC_PERFORMANCE_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/performance_data.cpp)
add_custom_command(
  OUTPUT ${ATC_PERFORMANCE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${ATC_PERFORMANCE_CSV} -DOUTPUT=${ATC_PERFORMANCE_CPP}
          -DNAMESPACE=atc::simulator::detail -DSYMBOL=kEmbeddedPerformanceCsv
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${ATC_PERFORMANCE_CSV} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the aircraft performance table")

# Generated code builds without the project's warning set.
add_library(atm_sim_data OBJECT ${ATC_PERFORMANCE_CPP})
target_compile_features(atm_sim_data PRIVATE cxx_std_20)

add_library(atm_sim STATIC $<TARGET_OBJECTS:atm_sim_data>)
target_include_directories(atm_sim PUBLIC include)
target_compile_features(atm_sim PUBLIC cxx_std_20)
target_link_libraries(atm_sim
  PUBLIC Eigen3::Eigen atm_common atm_icd
  PRIVATE atc_warnings SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense)

# World: units, atmosphere, geodesy, categories, trajectories.
target_sources(atm_sim PRIVATE
  src/units.cpp
  src/isa.cpp
  src/geodesy.cpp
  src/category.cpp
  src/trajectory.cpp)

# Scenario files: JSON Lines reading (with checks naming file, line and key) and writing.
target_sources(atm_sim PRIVATE
  src/scenario_file.cpp)
target_link_libraries(atm_sim PRIVATE nlohmann_json::nlohmann_json)

# Flight model: performance, point-mass ODE, guidance, commands, CVODE integration.
target_sources(atm_sim PRIVATE
  src/performance.cpp
  src/guidance.cpp
  src/point_mass_model.cpp
  src/atc_command.cpp
  src/plan_route.cpp
  src/icd_reports.cpp
  src/newton_lu_solver.cpp
  src/flight_integrator.cpp)

# Prediction, the separation check and scenarios.
target_sources(atm_sim PRIVATE
  src/trajectory_predictor.cpp
  src/separation_check.cpp
  src/scenario_traffic.cpp
  src/scenario_flight.cpp
  src/uncertainty.cpp
  src/scenario_generator.cpp
  src/encounter.cpp)

# Route network: airways and fixes, the synthetic generator, the real navigation data reader.
target_sources(atm_sim PRIVATE
  src/route_network.cpp
  src/airway_generator.cpp
  src/navdata_reader.cpp)

# Conflict detection: separation minima, trajectory- and state-based detectors, spatial index.
target_sources(atm_sim PRIVATE
  src/conflict_detection.cpp
  src/state_detection.cpp
  src/spatial_index.cpp)

# atc-sim: thin main, one subcommand per file; DDS through atm_dds's TrafficDds.
atc_program(atc-sim
  SOURCES app/main.cpp app/scenario_source.cpp app/scenarios_command.cpp app/detect_command.cpp
          app/bench_command.cpp app/run_command.cpp
  LINK atm_sim atm_dds nlohmann_json::nlohmann_json)
