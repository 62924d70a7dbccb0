# Run by ctest (cmake/level_probes.cmake): builds probe TARGET in BUILD_DIR and checks the outcome.
# EXPECT "builds": it must build. EXPECT "fails": it must fail, and because HEADER is not
# found (GCC and Clang wording), not for any other reason.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(EXPECT STREQUAL "builds")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${TARGET} should build (a legal include of ${HEADER}):\n${output}")
  endif()
  return()
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "${TARGET} built: ${HEADER} is visible to a module that does not depend on its module")
endif()
string(REGEX MATCH "${HEADER}: No such file or directory|'${HEADER}' file not found" missing "${output}")
if(NOT missing)
  message(FATAL_ERROR "${TARGET} failed, but not because ${HEADER} is missing:\n${output}")
endif()
