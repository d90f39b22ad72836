# floatdyn: coupled time-domain simulator of floating offshore wind turbines.
cmake_minimum_required(VERSION 3.20)
project(floatdyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOATDYN_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O2 (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(FLOATDYN_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida cvode arkode sunlinsolklu sunmatrixsparse nvecserial)
# Debian installs both serial and OpenMPI HDF5; insist on the serial C library.
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "floatdyn needs the serial HDF5 library (found a parallel one: ${HDF5_C_LIBRARIES})")
endif()
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
# The optional Python module (src/python/): built when Debian's pybind11 and the headers of /usr/bin/python3
# are found. Its libraries are then compiled position-independent, so that the module (a shared object) can
# link them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(FLOATDYN_PYTHON_MODULE ON)
  message(STATUS "floatdyn: building the Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
else()
  set(FLOATDYN_PYTHON_MODULE OFF)
  message(STATUS "floatdyn: not building the Python module (needs python3-dev and python3-pybind11)")
endif()

# The optional MPI path of `floatdyn sweep` (src/system/mpi_sweep.cpp): on by default when an MPI C library is
# found (Debian's libopenmpi-dev); without it a sweep uses this machine's cores only.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  option(FLOATDYN_MPI "Build the MPI path of floatdyn sweep" ON)
else()
  set(FLOATDYN_MPI OFF)
endif()
if(FLOATDYN_MPI)
  message(STATUS "floatdyn: sweeps under MPI (${MPI_C_LIBRARIES}; mpirun: ${MPIEXEC_EXECUTABLE})")
elseif(MPI_C_FOUND)
  message(STATUS "floatdyn: sweeps without MPI (FLOATDYN_MPI=OFF)")
else()
  message(STATUS "floatdyn: sweeps without MPI (needs libopenmpi-dev and openmpi-bin)")
endif()

# The version string stored in every result file (project version plus the git commit) is written at build
# time by src/write_version.cmake.

add_subdirectory(integrators)
add_subdirectory(models)
add_subdirectory(src)
if(FLOATDYN_PYTHON_MODULE)
  add_subdirectory(src/python)
endif()

enable_testing()
add_subdirectory(tests)
