# Writes a C++ source defining `${NAMESPACE}::${SYMBOL}` (a std::string_view) from a text file.
file(READ ${INPUT} content)
set(delim "atc_embed")
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n#include <string_view>\nnamespace ${NAMESPACE} {\nextern const std::string_view ${SYMBOL};\nconst std::string_view ${SYMBOL} = R\"${delim}(${content})${delim}\";\n}\n")
