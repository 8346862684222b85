find_package(GTest REQUIRED)
include(GoogleTest)

# unit: fast (seconds), also built and run under ASan+UBSan in CI.
# physics: validation against analytic or published values (minutes), Release build only.
# physics_long: the same kind of checks whose runs take longer than CI allows (the long_range
#        liquid of physics version 3 costs ~3x the pairwise force per step): ~1 h on 2 cores,
#        run with `ctest --test-dir build -L physics_long`; not part of scripts/test.sh.
# slurm: against a real one-node Slurm cluster (scripts/slurm-one-node.sh, a CTest fixture),
#        Release build only; run by scripts/test.sh after the other Release tests.
file(GLOB FRACSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
file(GLOB FRACSPH_PHYSICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)
file(GLOB FRACSPH_PHYSICS_LONG_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics_long/*.cpp)
file(GLOB FRACSPH_SLURM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/*.cpp)

set(FRACSPH_SLURM_CLUSTER_DIR ${CMAKE_BINARY_DIR}/slurm-cluster)
set(suites unit physics physics_long)
if(NOT FRACSPH_SANITIZE)
  list(APPEND suites slurm)
endif()

foreach(suite ${suites})
  set(target fracsph_${suite}_tests)
  string(TOUPPER ${suite} SUITE)
  add_executable(${target} ${FRACSPH_${SUITE}_TESTS})
  target_link_libraries(${target} PRIVATE fracsph_campaign fracsph_reports GTest::gtest GTest::gtest_main fracsph_warnings)
  # The tests' own code only sets up, calls the libraries (built with the build type's flags)
  # and compares: -O1 halves its compile time against -O3 (test_analysis.cpp: 12.8 s against
  # 21.3 s), which is most of CI's build time, without changing what the libraries compute.
  target_compile_options(${target} PRIVATE -O1)
  target_compile_definitions(${target} PRIVATE
    FRACSPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FRACSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRACSPH_BINARY="$<TARGET_FILE:fracsph>"
    FRACSPH_SLURM_CLUSTER_DIR="${FRACSPH_SLURM_CLUSTER_DIR}")
  add_dependencies(${target} fracsph)
  if(suite STREQUAL "slurm")
    gtest_discover_tests(${target} PROPERTIES LABELS slurm FIXTURES_REQUIRED slurm_cluster
                         RESOURCE_LOCK slurm_cluster TIMEOUT 300 DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${target} PROPERTIES LABELS ${suite} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

if(NOT FRACSPH_SANITIZE)
  # The cluster: started once before the Slurm tests, stopped (by its pids) after them. MaxArraySize
  # is 4 so that a small study is split into several arrays with index offsets, as on a real cluster
  # with a large one.
  add_test(NAME slurm_cluster_start COMMAND ${CMAKE_COMMAND} -E env SLURM_ONE_NODE_MAX_ARRAY_SIZE=4
           ${PROJECT_SOURCE_DIR}/scripts/slurm-one-node.sh start ${FRACSPH_SLURM_CLUSTER_DIR} --or-skip)
  add_test(NAME slurm_cluster_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-one-node.sh stop
           ${FRACSPH_SLURM_CLUSTER_DIR})
  set_tests_properties(slurm_cluster_start PROPERTIES FIXTURES_SETUP slurm_cluster LABELS slurm TIMEOUT 120)
  set_tests_properties(slurm_cluster_stop PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS slurm TIMEOUT 60)
endif()
