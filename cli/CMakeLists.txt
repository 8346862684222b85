# The fracsph command line: one file per command group (simulate, campaign, slurm, analysis) and
# the app that joins them. It sits above campaign/ and reports/, which know nothing of it.
file(GLOB FRACSPH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FRACSPH_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fracsph_cli STATIC ${FRACSPH_CLI_SOURCES})
target_link_libraries(fracsph_cli PUBLIC fracsph_campaign fracsph_reports CLI11::CLI11 PRIVATE fracsph_warnings)
add_executable(fracsph main.cpp)
target_link_libraries(fracsph PRIVATE fracsph_cli fracsph_warnings)
set_target_properties(fracsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
