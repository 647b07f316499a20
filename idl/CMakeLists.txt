# atm_icd: the ICD's messages as plain C++ (no DDS); atm_idl: the types fastddsgen generates from
# atm.idl at build time; atm_dds: our DDS layer, converting the one to the other per topic.

add_library(atm_icd STATIC)
target_include_directories(atm_icd PUBLIC icd/include)
target_compile_features(atm_icd PUBLIC cxx_std_20)
target_link_libraries(atm_icd PUBLIC nlohmann_json::nlohmann_json PRIVATE atc_warnings)
target_sources(atm_icd PRIVATE
  icd/src/names.cpp
  icd/src/json.cpp
  icd/src/utc_time.cpp)
set_target_properties(atm_icd PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ATM_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/atm.idl)
set(ATM_IDL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ATM_IDL_TMP_DIR ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)
set(ATM_IDL_GENERATED
  ${ATM_IDL_GEN_DIR}/atm.h
  ${ATM_IDL_GEN_DIR}/atm.cxx
  ${ATM_IDL_GEN_DIR}/atmPubSubTypes.h
  ${ATM_IDL_GEN_DIR}/atmPubSubTypes.cxx)

# No -typeobject: Cyclone DDS rejects the type information Fast DDS would announce.
add_custom_command(
  OUTPUT ${ATM_IDL_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ATM_IDL_GEN_DIR} ${ATM_IDL_TMP_DIR}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${ATM_IDL_GEN_DIR} -t ${ATM_IDL_TMP_DIR} ${ATM_IDL_FILE}
  DEPENDS ${ATM_IDL_FILE}
  COMMENT "Generating the DDS types from atm.idl (fastddsgen)"
  VERBATIM)

# Generated code: no project warning set (it is not ours to fix).
add_library(atm_idl STATIC ${ATM_IDL_GENERATED})
target_include_directories(atm_idl SYSTEM PUBLIC ${ATM_IDL_GEN_DIR})
target_compile_features(atm_idl PUBLIC cxx_std_20)
set_target_properties(atm_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(atm_idl PUBLIC fastrtps fastcdr)

add_library(atm_dds STATIC)
target_include_directories(atm_dds PUBLIC include)
target_compile_features(atm_dds PUBLIC cxx_std_20)
# The generated types and Fast DDS stay inside: programs see the plain ICD types only.
target_link_libraries(atm_dds PUBLIC atm_icd atm_common PRIVATE atm_idl fastrtps fastcdr atc_warnings)
target_sources(atm_dds PRIVATE
  src/topics.cpp
  src/profiles.cpp
  src/participant.cpp
  src/bound_check.cpp
  src/type_support.cpp
  src/endpoint.cpp)
# One converter per topic between the plain ICD types and the generated ones.
target_sources(atm_dds PRIVATE
  src/track_codec.cpp
  src/flight_plan_codec.cpp
  src/clearance_codec.cpp
  src/conflict_codec.cpp
  src/advisory_codec.cpp
  src/health_codec.cpp)
# The traffic side of the contract, for the programs that fly or replay traffic.
target_sources(atm_dds PRIVATE src/traffic.cpp)
# Pacing by the programs downstream (their atm/health progress).
target_sources(atm_dds PRIVATE src/progress_pacer.cpp)
# A private domain leased for a run that starts its own programs.
target_sources(atm_dds PRIVATE src/private_domain.cpp)

# The IDL itself, for programs built by other DDS implementations (tests/interop).
set(ATM_IDL_FILE ${ATM_IDL_FILE} CACHE INTERNAL "The normative IDL of the ATM topics")
