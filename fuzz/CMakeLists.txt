# libFuzzer targets (clang only): -DFRACSPH_BUILD_FUZZ=ON with CMAKE_CXX_COMPILER=clang++.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "FRACSPH_BUILD_FUZZ needs clang; fuzz targets skipped")
  return()
endif()
add_executable(fuzz_study fuzz_study.cpp)
target_compile_options(fuzz_study PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_study PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_study PRIVATE fracsph_campaign fracsph_warnings)
