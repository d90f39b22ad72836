# The Python module `floatdyn` (pybind11): the application layer (floatdyn_app) seen from Python, written to
# build/python/ so that PYTHONPATH=build/python makes it importable by /usr/bin/python3.
set_target_properties(floatdyn_app floatdyn_models floatdyn_integrators PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # -fPIC alone lets GCC assume any exported function may be interposed, which stops it inlining them within a
  # file; nothing interposes floatdyn's functions, so keep the executable's optimisation.
  target_compile_options(floatdyn_app PRIVATE -fno-semantic-interposition)
  target_compile_options(floatdyn_models PRIVATE -fno-semantic-interposition)
  target_compile_options(floatdyn_integrators PRIVATE -fno-semantic-interposition)
endif()
# No link-time optimisation (pybind11's default in Release): the libraries are not LTO objects, so it would only
# slow the link of the one module file.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(floatdyn_python MODULE floatdyn_module.cpp)
target_link_libraries(floatdyn_python PRIVATE floatdyn_app)
set_target_properties(floatdyn_python PROPERTIES OUTPUT_NAME floatdyn LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
