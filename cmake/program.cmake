# atc_program(NAME SOURCES <files>... [LINK <libraries>...]): one of the project's programs, declared
# once: its sources, the warning set, the version and git revision its --version prints
# (ATC_VERSION, atc/git_revision.hpp), the programs' frame (atm_program) and CLI11, and its
# installation into the binary directory.
include(GNUInstallDirs)

function(atc_program name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK")
  if(NOT arg_SOURCES OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "atc_program(${name}): SOURCES <files>... [LINK <libraries>...]")
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} atm_program atc_git_revision CLI11::CLI11
                        atc_warnings)
  target_compile_definitions(${name} PRIVATE ATC_VERSION="${PROJECT_VERSION}")
  # The mains declare the options.
  foreach(source IN LISTS arg_SOURCES)
    if(source MATCHES "main\\.cpp$")
      atc_cli11_sources(${source})
    endif()
  endforeach()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
