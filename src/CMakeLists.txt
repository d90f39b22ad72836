# The application: assembles models into one problem, reads inputs, writes results, the CLI.
file(GLOB_RECURSE FLOATDYN_APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/system/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER FLOATDYN_APP_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")
add_library(floatdyn_app ${FLOATDYN_APP_SOURCES})
set(FLOATDYN_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/floatdyn_version.hpp)
add_custom_target(floatdyn_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${FLOATDYN_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${FLOATDYN_VERSION_HEADER}
  COMMENT "floatdyn version header")
add_dependencies(floatdyn_app floatdyn_version)
target_include_directories(floatdyn_app PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(floatdyn_app SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(floatdyn_app PUBLIC floatdyn_models floatdyn_integrators ${HDF5_C_LIBRARIES} yaml-cpp)
target_compile_definitions(floatdyn_app PUBLIC ${HDF5_C_DEFINITIONS})

if(FLOATDYN_MPI)
  target_link_libraries(floatdyn_app PRIVATE MPI::MPI_C)
  set_source_files_properties(system/mpi_sweep.cpp PROPERTIES COMPILE_DEFINITIONS FLOATDYN_HAVE_MPI)
endif()

add_executable(floatdyn cli/main.cpp)
target_link_libraries(floatdyn PRIVATE floatdyn_app)
set_target_properties(floatdyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
