# atm_recording: the SQLite recording of the ICD topics (docs/ICD.md "Recording"), its tables,
# writer and reader, on the plain ICD types only (no DDS), shared by atc-record, atc-replay, the
# shadow evaluation and the tests.
add_library(atm_recording STATIC
  src/recording_edit.cpp
  src/recording_reader.cpp
  src/recording_schema.cpp
  src/recording_writer.cpp
  src/sqlite_db.cpp)
target_include_directories(atm_recording PUBLIC include)
target_link_libraries(atm_recording PUBLIC atm_icd atm_common PRIVATE SQLite::SQLite3 atc_warnings)

# atc-record and atc-replay: thin mains; record_run.cpp and replay_run.cpp their DDS edges;
# topic_list.cpp their --topics.
atc_program(atc-record
  SOURCES record_main.cpp record_run.cpp topic_list.cpp
  LINK atm_recording atm_dds nlohmann_json::nlohmann_json)
atc_program(atc-replay
  SOURCES replay_main.cpp replay_run.cpp topic_list.cpp
  LINK atm_recording atm_dds nlohmann_json::nlohmann_json)
