# GoogleTest, mirroring the three code layers: tests/integrators, tests/models, tests/app.
include(GoogleTest)
foreach(layer integrators models app)
  file(GLOB FLOATDYN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(FLOATDYN_TEST_SOURCES)
    add_executable(test_${layer} ${FLOATDYN_TEST_SOURCES})
    target_link_libraries(test_${layer} PRIVATE floatdyn_app GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${layer} PRIVATE
      FLOATDYN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FLOATDYN_BINARY="$<TARGET_FILE:floatdyn>")
    add_dependencies(test_${layer} floatdyn)
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
