# fracsph_reports: analysis of a finished (or running) campaign: the scaling-law fit (paper
# eq. 10), exported tables, plots (gnuplot) and the report. Reads the campaign store; never
# runs the solver.
file(GLOB FRACSPH_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fracsph_reports STATIC ${FRACSPH_REPORTS_SOURCES})
target_link_libraries(fracsph_reports PUBLIC fracsph_campaign PRIVATE Eigen3::Eigen fracsph_warnings)
# Eigen with -march=native (AVX-512): GCC 12's false -Wmaybe-uninitialized inside its own
# intrinsics headers (as for solver/velocity_fit.cpp).
if(FRACSPH_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(scaling_fit.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()
