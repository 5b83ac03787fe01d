# Unit tests (GoogleTest) and benchmarks (Google Benchmark) of the DEM library.
#   cmake -S tests -B build/tests -DCMAKE_BUILD_TYPE=Release && cmake --build build/tests -j2
#   ctest --test-dir build/tests --output-on-failure         (label: dem)
# The benchmarks are build/tests/benchmarks/dem/demBenchmarks (not registered with ctest).
cmake_minimum_required(VERSION 3.21)
project(ccdmTests LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The DEM library itself, built here too (the copy to platforms/lib is left to src/dem's own build).
set(CCDM_DEM_COPY_TO_PLATFORMS OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../src/dem ${CMAKE_CURRENT_BINARY_DIR}/ccdmDem)

find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

add_subdirectory(dem)
add_subdirectory(benchmarks/dem/stokesRebound)  # a study, no Google Benchmark needed

find_package(benchmark QUIET)
if(benchmark_FOUND)
    add_subdirectory(benchmarks/dem)
else()
    message(STATUS "Google Benchmark not found: DEM benchmarks not built")
endif()
