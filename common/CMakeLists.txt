# What every program and library shares and none owns (docs/ARCHITECTURE.md).

# atm_common: for libraries and programs alike (the nearest-rank quantile, the input error every
# library's derives from, logging through spdlog, the contract failure, the configurations' key
# tables and their strict TOML reader, the pacing of recorded data on its own timing).
add_library(atm_common STATIC src/log.cpp src/contract.cpp src/config_keys.cpp src/domain.cpp
            src/playback_pacer.cpp)
target_include_directories(atm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(atm_common PUBLIC fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE spdlog::spdlog tomlplusplus::tomlplusplus atc_warnings)

# atm_program: the programs' frame (the command line, --version, exit codes, stop signals, the
# child processes a program runs);
# programs link it through atc_program (cmake/program.cmake), libraries never.
add_library(atm_program STATIC src/program.cpp src/stop_signal.cpp src/child_process.cpp)
target_link_libraries(atm_program PUBLIC atm_common PRIVATE CLI11::CLI11 atc_warnings)
atc_cli11_sources(src/program.cpp)
