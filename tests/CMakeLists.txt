find_package(GTest REQUIRED)
include(GoogleTest)

# unit: fast (seconds), also built and run under ASan+UBSan in CI.
# physics: validation against analytic or published values (minutes), Release build only.
file(GLOB FRACSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
file(GLOB FRACSPH_PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)

foreach(suite unit physics)
  set(target fracsph_${suite}_tests)
  string(TOUPPER ${suite} SUITE)
  add_executable(${target} ${FRACSPH_${SUITE}_TESTS})
  target_link_libraries(${target} PRIVATE fracsph_campaign fracsph_reports GTest::gtest GTest::gtest_main fracsph_warnings)
  target_compile_definitions(${target} PRIVATE
    FRACSPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FRACSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRACSPH_BINARY="$<TARGET_FILE:fracsph>")
  add_dependencies(${target} fracsph)
  gtest_discover_tests(${target} PROPERTIES LABELS ${suite} DISCOVERY_TIMEOUT 60)
endforeach()
