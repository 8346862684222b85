# Scene and study files, the command line. Calls the solver through solver/simulation.hpp only.
file(GLOB FRACSPH_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FRACSPH_CAMPAIGN_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fracsph_campaign STATIC ${FRACSPH_CAMPAIGN_SOURCES})
target_link_libraries(fracsph_campaign PUBLIC fracsph_solver fracsph_db nlohmann_json::nlohmann_json yaml-cpp CLI11::CLI11 PRIVATE fracsph_warnings)
add_executable(fracsph main.cpp)
target_link_libraries(fracsph PRIVATE fracsph_campaign fracsph_reports fracsph_warnings)
set_target_properties(fracsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
