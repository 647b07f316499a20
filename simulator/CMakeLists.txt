# atm_sim: the world model (no DDS); atc-sim: the program that flies and publishes traffic.

# The aircraft performance table is compiled into the library so that no program depends on
# finding a data file at run time.
set(ATC_PERFORMANCE_CSV ${CMAKE_CURRENT_SOURCE_DIR}/data/aircraft_performance.csv)
set(ATC_PERFORMANCE_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/performance_data.cpp)
add_custom_command(
  OUTPUT ${ATC_PERFORMANCE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${ATC_PERFORMANCE_CSV} -DOUTPUT=${ATC_PERFORMANCE_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${ATC_PERFORMANCE_CSV} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the aircraft performance table")

add_library(atm_sim STATIC)
target_include_directories(atm_sim PUBLIC include)
target_compile_features(atm_sim PUBLIC cxx_std_20)
target_link_libraries(atm_sim
  PUBLIC Eigen3::Eigen
  PRIVATE atc_warnings SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint)

# World: units, atmosphere, geodesy, categories, trajectories.
target_sources(atm_sim PRIVATE
  src/units.cpp
  src/isa.cpp
  src/geodesy.cpp
  src/category.cpp
  src/trajectory.cpp)
