# fracsph_solver: physics only. No SQLite, no YAML, no campaign words.
file(GLOB FRACSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
add_library(fracsph_solver STATIC ${FRACSPH_SOLVER_SOURCES} ${FRACSPH_CODE_VERSION_CPP})
add_dependencies(fracsph_solver fracsph_code_version)
target_include_directories(fracsph_solver PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_include_directories(fracsph_solver SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(fracsph_solver PUBLIC ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen fracsph_warnings)
fracsph_eigen_sources(velocity_fit.cpp)  # the exponential fit (Eigen); see the top CMakeLists
