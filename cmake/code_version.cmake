# Writes OUT (a C++ source defining fracsph::code_version) from `git describe` of SRC.
# Run at every build (target fracsph_code_version), so the provenance stored with every result
# names the commit the binary was built from, not the one CMake was configured at. The file is
# only rewritten when the text changes, so an unchanged commit recompiles nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${SRC}
  OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT version)
  set(version "unknown")
endif()
set(text "// Generated at build time by cmake/code_version.cmake.\n#include \"solver/version.hpp\"\nnamespace fracsph {\nconst char* const code_version = \"${version}\";\n}  // namespace fracsph\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
