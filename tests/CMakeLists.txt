# GoogleTest, mirroring the three code layers: tests/integrators, tests/models, tests/app. Each test binary
# links only its own layer, so the tests also check that the layers stay apart.
include(GoogleTest)
set(FLOATDYN_LAYER_LIBRARY_integrators floatdyn_integrators)
set(FLOATDYN_LAYER_LIBRARY_models floatdyn_models)
set(FLOATDYN_LAYER_LIBRARY_app floatdyn_app)
foreach(layer integrators models app)
  file(GLOB FLOATDYN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(FLOATDYN_TEST_SOURCES)
    add_executable(test_${layer} ${FLOATDYN_TEST_SOURCES})
    target_link_libraries(test_${layer} PRIVATE ${FLOATDYN_LAYER_LIBRARY_${layer}} GTest::gtest GTest::gtest_main)
    target_include_directories(test_${layer} PRIVATE ${CMAKE_SOURCE_DIR})
    target_compile_definitions(test_${layer} PRIVATE FLOATDYN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    if(layer STREQUAL "app")
      target_compile_definitions(test_app PRIVATE FLOATDYN_BINARY="$<TARGET_FILE:floatdyn>")
      add_dependencies(test_app floatdyn)
      if(FLOATDYN_MPI)
        target_compile_definitions(test_app PRIVATE FLOATDYN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
      endif()
    endif()
    # The ctest names are the gtest names (each parameterised suite names its cases), without the printed value.
    if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++'s <regex> under the
      # sanitizers' instrumentation (scripts/test --sanitize builds with -Werror).
      target_compile_options(test_${layer} PRIVATE -Wno-maybe-uninitialized)
    endif()
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 900)
    list(APPEND FLOATDYN_TEST_BINARIES $<TARGET_FILE:test_${layer}>)
  endif()
endforeach()
add_test(NAME readable_test_names
         COMMAND ${CMAKE_COMMAND} "-DTEST_BINARIES=${FLOATDYN_TEST_BINARIES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readable_test_names.cmake)

# Notebooks executed headless on small studies (Debian's python3 with h5py, matplotlib, nbconvert).
add_test(NAME notebook_convergence
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/convergence_notebook.sh $<TARGET_FILE:floatdyn> ${CMAKE_SOURCE_DIR})
set_tests_properties(notebook_convergence PROPERTIES TIMEOUT 600)
add_test(NAME notebook_paper_cases
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/paper_cases_notebook.sh $<TARGET_FILE:floatdyn> ${CMAKE_SOURCE_DIR})
set_tests_properties(notebook_paper_cases PROPERTIES TIMEOUT 900)

# The docs' commands, run as printed, and the numbers the docs quote from them (tests/docs/doc_claims.py).
add_test(NAME doc_claims
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_claims.py $<TARGET_FILE:floatdyn> ${CMAKE_SOURCE_DIR})
set_tests_properties(doc_claims PROPERTIES TIMEOUT 900)
# And the heavy claims apart (the RAO sweeps of case 3, the paper's model over case 4's 600 s records, the README's
# sweep, the long prescribed-motion runs: about 7 minutes on one core), started first (COST) so that the other
# tests run beside them.
add_test(NAME doc_claims_heavy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_claims.py $<TARGET_FILE:floatdyn> ${CMAKE_SOURCE_DIR}
                 --heavy-only)
set_tests_properties(doc_claims_heavy PROPERTIES TIMEOUT 1800 COST 10000)

# The Python module (built when pybind11 and the Python headers are found): tests/python/test_module.py with
# the interpreter it was built for, against the CLI's outputs for the same decks.
if(FLOATDYN_PYTHON_MODULE)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py $<TARGET_FILE:floatdyn>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python" TIMEOUT 120)
endif()
