# Scene and study files, the job store, the worker pool and Slurm. Calls the solver through
# solver/simulation.hpp only; the command line that drives it is cli/.
file(GLOB FRACSPH_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracsph_campaign STATIC ${FRACSPH_CAMPAIGN_SOURCES})
target_link_libraries(fracsph_campaign PUBLIC fracsph_solver fracsph_db nlohmann_json::nlohmann_json yaml-cpp PRIVATE fracsph_warnings)
