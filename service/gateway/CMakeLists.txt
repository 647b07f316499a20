# --- atc-gateway: surveillance feeds in, atm/tracks out (main.cpp thin; gateway_run.cpp its run;
# gateway_source.cpp its sources' lines and datagrams; gateway_config.cpp its configuration file;
# gateway_emit.cpp the output direction; gateway_bench.cpp its benchmark). The codecs are atm_surveillance's.
atc_program(atc-gateway
  SOURCES main.cpp gateway_bench.cpp gateway_config.cpp gateway_emit.cpp gateway_run.cpp
          gateway_source.cpp
  LINK atm_surveillance atm_dds nlohmann_json::nlohmann_json)
# --- end atc-gateway
