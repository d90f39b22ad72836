# Fails when a test binary lists a test whose parameter GoogleTest can only print as raw bytes
# ("GetParam() = 40-byte object <B9-AB ...>"): every parameterised test needs a name generator and a PrintTo.
# Usage: cmake -DTEST_BINARIES="a;b;c" -P readable_test_names.cmake
foreach(binary IN LISTS TEST_BINARIES)
  execute_process(COMMAND ${binary} --gtest_list_tests OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${binary} --gtest_list_tests failed (${status})")
  endif()
  string(REGEX MATCHALL "[^\n]*-byte object <[^\n]*" raw "${listing}")
  if(raw)
    list(JOIN raw "\n" lines)
    message(FATAL_ERROR "${binary}: parameters printed as raw bytes (add PrintTo and a name generator):\n${lines}")
  endif()
endforeach()
