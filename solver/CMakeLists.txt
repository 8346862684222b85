# fracsph_solver: physics only. No SQLite, no YAML, no campaign words.
file(GLOB FRACSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
add_library(fracsph_solver STATIC ${FRACSPH_SOLVER_SOURCES} ${FRACSPH_CODE_VERSION_CPP})
add_dependencies(fracsph_solver fracsph_code_version)
target_include_directories(fracsph_solver PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_include_directories(fracsph_solver SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(fracsph_solver PUBLIC ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen fracsph_warnings)
# With -march=native (AVX-512), GCC 12 reports a false -Wmaybe-uninitialized inside its own
# avx512fintrin.h as inlined into Eigen's packet math (the `__m512d __Y = __Y;` idiom of
# _mm512_undefined_pd), and in the sanitizer build also -Wuninitialized; it says nothing about our code.
if(FRACSPH_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(velocity_fit.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()
