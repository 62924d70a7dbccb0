# Native build: one GoogleTest executable per core module (native_tests/<module>/), so a module
# can be built and tested on its own, and the benchmarks.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB INK_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/native_tests/*)
foreach(dir ${INK_TEST_DIRS})
  get_filename_component(module ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND TARGET ink_${module})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp ${CMAKE_SOURCE_DIR}/native_tests/support/*.cpp)
    if(sources)
      add_executable(test_${module} ${sources})
      target_link_libraries(test_${module} PRIVATE ink_core GTest::gtest GTest::gtest_main)
      target_compile_definitions(test_${module} PRIVATE INK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# Benchmarks (bench/): our own harness, compiled natively here and to wasm in cmake/wasm.cmake,
# so scripts/bench measures both in one run.
file(GLOB INK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
file(GLOB INK_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native_tests/support/*.cpp)
add_executable(ink_bench ${INK_BENCH_SOURCES} ${INK_SUPPORT_SOURCES})
target_link_libraries(ink_bench PRIVATE ink_core)
target_compile_definitions(ink_bench PRIVATE INK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Corpus fits through the Editor as JSON, for the wasm parity test (web/test/parity.test.mjs).
add_executable(ink_fit_dump ${CMAKE_SOURCE_DIR}/native_tests/parity/fit_dump.cpp ${INK_SUPPORT_SOURCES})
target_link_libraries(ink_fit_dump PRIVATE ink_core)
target_compile_definitions(ink_fit_dump PRIVATE INK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
