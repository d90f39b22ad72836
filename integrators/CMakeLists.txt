# Numerics only: knows no physics and no files.
file(GLOB_RECURSE FLOATDYN_INTEGRATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(floatdyn_integrators ${FLOATDYN_INTEGRATOR_SOURCES})
target_include_directories(floatdyn_integrators PUBLIC ${CMAKE_SOURCE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(floatdyn_integrators PUBLIC Eigen3::Eigen ${KLU_LIBRARY}
  SUNDIALS::ida SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial)
