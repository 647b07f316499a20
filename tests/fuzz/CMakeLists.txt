# The fuzz targets: a build tree of their own (clang, libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer) that compiles only the surveillance codecs and what their headers
# need, configured and run by run_fuzz.sh (ctest label fuzz). Not part of the main build.
cmake_minimum_required(VERSION 3.25)
project(atc_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (CMAKE_CXX_COMPILER=clang++)")
endif()
find_package(date CONFIG REQUIRED)
find_package(ZLIB REQUIRED)

set(ATC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -g -O1)

file(GLOB codec_sources CONFIGURE_DEPENDS ${ATC_ROOT}/service/surveillance/src/*.cpp)
add_library(codecs STATIC ${codec_sources} ${ATC_ROOT}/idl/icd/src/utc_time.cpp)
target_include_directories(codecs PUBLIC ${ATC_ROOT}/service/surveillance/include
                           ${ATC_ROOT}/idl/icd/include ${ATC_ROOT}/simulator/include
                           ${ATC_ROOT}/common/include)
target_compile_options(codecs PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(codecs PUBLIC ${sanitizers})
target_link_libraries(codecs PUBLIC date::date-tz ZLIB::ZLIB)

foreach(target sbs_line_fuzz asterix_block_fuzz pcap_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE codecs)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
