# atm_surveillance: the surveillance codecs (SBS-1, ASTERIX, pcap captures, OpenSky files), the
# feeds and the trackers that turn reports into ICD track samples, on the plain ICD types only (no
# DDS), shared by atc-gateway, the tests and the fuzzers.
add_library(atm_surveillance STATIC
  src/asterix_editions.cpp
  src/asterix_encoder.cpp
  src/asterix_feed.cpp
  src/asterix_record.cpp
  src/asterix_report.cpp
  src/duplicate_filter.cpp
  src/opensky_file.cpp
  src/pcap_reader.cpp
  src/receiver_clock.cpp
  src/report_drop.cpp
  src/sample_interval.cpp
  src/sbs_feed.cpp
  src/sbs_message.cpp
  src/sbs_tracker.cpp
  src/stereographic.cpp
  src/track_fusion.cpp)
target_include_directories(atm_surveillance PUBLIC include)
target_link_libraries(atm_surveillance PUBLIC atm_icd atm_sim PRIVATE atm_common date::date-tz
                      ZLIB::ZLIB nlohmann_json::nlohmann_json atc_warnings)
