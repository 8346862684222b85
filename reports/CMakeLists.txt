# fracsph_reports: analysis of a finished (or running) campaign: the scaling-law fit (paper
# eq. 10), exported tables, plots (gnuplot) and the report. Reads the campaign store; never
# runs the solver.
file(GLOB FRACSPH_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracsph_reports STATIC ${FRACSPH_REPORTS_SOURCES})
target_link_libraries(fracsph_reports PUBLIC fracsph_campaign PRIVATE Eigen3::Eigen fracsph_warnings)
fracsph_eigen_sources(scaling_fit.cpp)  # least squares (Eigen); see the top CMakeLists
