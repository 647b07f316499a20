# Top-level build of the ATC decision-support system.
cmake_minimum_required(VERSION 3.25)
project(atc_advisor VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(date CONFIG REQUIRED)  # libhowardhinnant-date-dev: time zones from tzdata
find_package(SQLite3 3.40 REQUIRED)  # libsqlite3-dev: recordings
find_package(ZLIB REQUIRED)  # zlib1g-dev: gzip-compressed OpenSky files
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

include(cmake/warnings.cmake)
include(cmake/program.cmake)

# The git revision for --version and model headers, refreshed at every build (a header, so that
# only the programs that print it recompile when it changes): target atc_git_revision.
set(ATC_GIT_REVISION_HEADER ${CMAKE_BINARY_DIR}/generated/revision/atc/git_revision.hpp)
add_custom_target(atc_git_revision_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ATC_GIT_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${ATC_GIT_REVISION_HEADER}
  COMMENT "Reading the git revision")
add_library(atc_git_revision INTERFACE)
target_include_directories(atc_git_revision INTERFACE ${CMAKE_BINARY_DIR}/generated/revision)
add_dependencies(atc_git_revision atc_git_revision_header)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(simulator)
add_subdirectory(trainer)
add_subdirectory(service)
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
