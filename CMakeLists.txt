cmake_minimum_required(VERSION 3.25)
# C: FindHDF5 test-compiles its C library with the C compiler.
project(perifrac VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PERIFRAC_WERROR "Treat compiler warnings as errors" OFF)
option(PERIFRAC_NATIVE "Optimise for the build machine (-march=native)" ON)
option(PERIFRAC_TESTS "Build the test suite" ON)
option(PERIFRAC_BENCH "Build the micro-benchmarks" OFF)
# Distributed runs (comm/, sync/partition): on where Open MPI and Zoltan are installed
# (scripts/install-deps.sh installs them); without them the build is one rank.
option(PERIFRAC_MPI "Build with MPI and Zoltan when they are found" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
# Checkpoints (io/checkpoint_file): the serial C library; the MPI issue switches to the
# parallel one (HDF5_PREFER_PARALLEL).
find_package(HDF5 REQUIRED COMPONENTS C)
set(PERIFRAC_HAVE_MPI OFF)
if(PERIFRAC_MPI)
  find_package(MPI COMPONENTS C CXX)
  # The library and header, not Debian's ZoltanConfig.cmake: its targets name the
  # unversioned Scotch libraries, which only the -dev packages of Scotch provide.
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
  find_library(ZOLTAN_LIBRARY trilinos_zoltan)
  if(MPI_FOUND AND ZOLTAN_INCLUDE_DIR AND ZOLTAN_LIBRARY)
    set(PERIFRAC_HAVE_MPI ON)
  else()
    message(STATUS "perifrac: MPI or Zoltan not found: a one-rank build")
  endif()
endif()
message(STATUS "perifrac: distributed runs (MPI + Zoltan): ${PERIFRAC_HAVE_MPI}")

set(PERIFRAC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(PERIFRAC_WERROR)
  list(APPEND PERIFRAC_WARNINGS -Werror)
endif()

file(GLOB_RECURSE PERIFRAC_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/perifrac/*.cpp)
list(FILTER PERIFRAC_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(perifrac_lib STATIC ${PERIFRAC_SOURCES})
target_include_directories(perifrac_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(perifrac_lib PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX hdf5::hdf5)
target_compile_options(perifrac_lib PRIVATE ${PERIFRAC_WARNINGS})
if(PERIFRAC_NATIVE)
  target_compile_options(perifrac_lib PUBLIC -march=native)
endif()
target_compile_definitions(perifrac_lib PUBLIC PERIFRAC_VERSION="${PROJECT_VERSION}")
if(PERIFRAC_HAVE_MPI)
  target_compile_definitions(perifrac_lib PUBLIC PERIFRAC_MPI)
  target_include_directories(perifrac_lib SYSTEM PRIVATE ${ZOLTAN_INCLUDE_DIR})
  target_link_libraries(perifrac_lib PUBLIC MPI::MPI_CXX ${ZOLTAN_LIBRARY})
endif()

add_executable(perifrac src/perifrac/app/main.cpp)
target_link_libraries(perifrac PRIVATE perifrac_lib CLI11::CLI11)
target_compile_options(perifrac PRIVATE ${PERIFRAC_WARNINGS})
set_target_properties(perifrac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(PERIFRAC_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
if(PERIFRAC_BENCH)
  add_subdirectory(bench)
endif()
