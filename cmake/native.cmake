# Native build: one GoogleTest executable per core module (native_tests/<module>/), so a module
# can be built and tested on its own, and the benchmarks.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(module ${INK_TEST_MODULES})
  ink_add_test_suite(${module})
  target_link_libraries(test_${module} PRIVATE GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60)
endforeach()

# Benchmarks (bench/): our own harness, compiled natively here and to wasm in cmake/wasm.cmake,
# so scripts/bench measures both in one run.
ink_add_bench()

# Corpus fits through the Editor as JSON, for the wasm parity test (web/test/parity.test.mjs).
add_executable(ink_fit_dump ${CMAKE_SOURCE_DIR}/native_tests/parity/fit_dump.cpp)
target_link_libraries(ink_fit_dump PRIVATE ink_test_support)

# A wrong include across levels fails to build: probes run by ctest.
include(${CMAKE_SOURCE_DIR}/cmake/level_probes.cmake)
