# Physics only: knows no integrator and no files. Depends on Eigen alone.
file(GLOB_RECURSE FLOATDYN_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(floatdyn_models ${FLOATDYN_MODEL_SOURCES})
target_include_directories(floatdyn_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(floatdyn_models PUBLIC Eigen3::Eigen)
target_compile_options(floatdyn_models PRIVATE -fopenmp-simd)  # "#pragma omp simd" loops (no OpenMP runtime)
