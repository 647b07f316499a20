# `cmake --install`: the programs, the shipped model, the DDS profiles, the configurations (the
# advisor's model path made the installed model's), the systemd units and their environment
# files, the ICD.
# With CMAKE_INSTALL_PREFIX=/usr the configuration goes to /etc/atc (GNUInstallDirs).
include(GNUInstallDirs)

set(ATC_BIN_DIR ${CMAKE_INSTALL_FULL_BINDIR})
set(ATC_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/atc)
set(ATC_SYSCONF_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/atc)
set(ATC_DOC_DIR ${CMAKE_INSTALL_FULL_DATADIR}/doc/atc)
# systemd reads units from /usr/lib/systemd/system and /usr/local/lib/systemd/system.
set(ATC_UNIT_DIR ${CMAKE_INSTALL_PREFIX}/lib/systemd/system)

# The programs install themselves (atc_program, cmake/program.cmake).
install(FILES deploy/models/atc-dqn.bin deploy/models/atc-dqn.eval.json
              deploy/models/atc-dqn.verified.eval.json deploy/models/README.md
        DESTINATION ${ATC_DATA_DIR}/models)
install(FILES deploy/dds/local.xml deploy/dds/local-udp.xml deploy/dds/local-shm.xml
              deploy/dds/multihost.xml
              deploy/dds/discovery-client.xml
        DESTINATION ${ATC_DATA_DIR}/dds)
install(FILES docs/ICD.md DESTINATION ${ATC_DOC_DIR})
install(FILES deploy/config/advisor-europe.toml DESTINATION ${ATC_DOC_DIR}/examples)

# The configuration as shipped, but for the model path (relative to a checkout in the file).
set(ATC_CONFIG_SOURCE ${PROJECT_SOURCE_DIR}/deploy/config/advisor.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ATC_CONFIG_SOURCE})
file(READ ${ATC_CONFIG_SOURCE} ATC_CONFIG)
set(ATC_CONFIG_MODEL_LINE "path = \"deploy/models/atc-dqn.bin\"")
string(FIND "${ATC_CONFIG}" "${ATC_CONFIG_MODEL_LINE}" ATC_CONFIG_MODEL_AT)
if(ATC_CONFIG_MODEL_AT EQUAL -1)
  message(FATAL_ERROR "${ATC_CONFIG_SOURCE}: no line ${ATC_CONFIG_MODEL_LINE} to install with "
                      "the installed model's path")
endif()
string(REPLACE "${ATC_CONFIG_MODEL_LINE}" "path = \"${ATC_DATA_DIR}/models/atc-dqn.bin\""
       ATC_CONFIG "${ATC_CONFIG}")
file(WRITE ${PROJECT_BINARY_DIR}/install/advisor.toml "${ATC_CONFIG}")

configure_file(deploy/systemd/atc-advisor.service.in
               ${PROJECT_BINARY_DIR}/install/atc-advisor.service @ONLY)
configure_file(deploy/systemd/atc-advisor.env.in ${PROJECT_BINARY_DIR}/install/atc-advisor.env
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/install/advisor.toml ${PROJECT_BINARY_DIR}/install/atc-advisor.env
        DESTINATION ${ATC_SYSCONF_DIR})
install(FILES ${PROJECT_BINARY_DIR}/install/atc-advisor.service DESTINATION ${ATC_UNIT_DIR})

# atc-gateway: its configuration as shipped (no source: the operator names the centre's feeds).
configure_file(deploy/systemd/atc-gateway.service.in
               ${PROJECT_BINARY_DIR}/install/atc-gateway.service @ONLY)
configure_file(deploy/systemd/atc-gateway.env.in ${PROJECT_BINARY_DIR}/install/atc-gateway.env
               @ONLY)
install(FILES deploy/config/gateway.toml ${PROJECT_BINARY_DIR}/install/atc-gateway.env
        DESTINATION ${ATC_SYSCONF_DIR})
install(FILES ${PROJECT_BINARY_DIR}/install/atc-gateway.service DESTINATION ${ATC_UNIT_DIR})

# atc-record: the topics recorded beside a live feed, for atc-shadow evaluate (deploy/SHADOW.md).
configure_file(deploy/systemd/atc-record.service.in
               ${PROJECT_BINARY_DIR}/install/atc-record.service @ONLY)
configure_file(deploy/systemd/atc-record.env.in ${PROJECT_BINARY_DIR}/install/atc-record.env
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/install/atc-record.env DESTINATION ${ATC_SYSCONF_DIR})
install(FILES ${PROJECT_BINARY_DIR}/install/atc-record.service DESTINATION ${ATC_UNIT_DIR})
install(FILES deploy/SHADOW.md DESTINATION ${ATC_DOC_DIR})
