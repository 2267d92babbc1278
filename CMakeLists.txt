cmake_minimum_required(VERSION 3.25)
# ITK's CMake config needs the C language enabled.
project(Osteon VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OSTEON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OSTEON_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(OSTEON_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# The OSG plugin is a shared module built from the static core libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(cmake/OsteonWarnings.cmake)
include(cmake/OsteonModules.cmake)
include(cmake/OsteonDependencies.cmake)

# Paths the executable and the tests fall back on when no --config is given.
set(OSTEON_CONFIG_DIR "${CMAKE_SOURCE_DIR}/config")
set(OSTEON_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding the read-only shared data sets (the real CT series)")

add_subdirectory(core)
add_subdirectory(osgkit)
add_subdirectory(osgplugins)
add_subdirectory(app)

if(OSTEON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OSTEON_BUILD_BENCH)
  add_subdirectory(bench)
endif()
