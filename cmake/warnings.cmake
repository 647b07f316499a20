# The warning set for the project's own code (never applied to generated code).
add_library(atc_warnings INTERFACE)
target_compile_options(atc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)

# atc_cli11_sources(<files>...): the files that declare CLI11 options. GCC 12 reports a false
# -Wnull-dereference inside CLI11's inlined string splitting there; it is off in them alone.
function(atc_cli11_sources)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
endfunction()
