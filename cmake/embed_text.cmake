# Writes a C++ source defining `atc::simulator::detail::kEmbeddedPerformanceCsv` from a text file.
file(READ ${INPUT} content)
set(delim "atc_embed")
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n#include <string_view>\nnamespace atc::simulator::detail {\nextern const std::string_view kEmbeddedPerformanceCsv;\nconst std::string_view kEmbeddedPerformanceCsv = R\"${delim}(${content})${delim}\";\n}\n")
