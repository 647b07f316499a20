# atm_common: what every program and library shares and none owns (docs/ARCHITECTURE.md).
add_library(atm_common INTERFACE)
target_include_directories(atm_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
