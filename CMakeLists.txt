cmake_minimum_required(VERSION 3.25)
project(rota VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")  # -O3: the AD element kernels run 2x faster than at -O2
add_compile_options(-Wall -Wextra -Wno-deprecated-declarations -Wno-restrict)  # -Wrestrict: GCC 12 false positive in std::string at -O3

option(ROTA_BUILD_TESTS "Build the test suite" ON)
option(ROTA_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
# NLopt: SLSQP, MMA and COBYLA for the structural optimization (src/rota/optimize). Debian installs
# two NLoptConfig.cmake (cmake/nlopt for the C library, cmake/nlopt_cxx for the C++ build) and a
# plain find_package(NLopt) takes the C one, without the NLopt::nlopt_cxx target: ask for the C++ one.
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)

# CHOLMOD (SuiteSparse) factors the section solver's warping stiffness.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_package(LAPACK REQUIRED)  # dgeev for the stability eigenproblems (threaded OpenBLAS via Debian's alternatives, one thread per call: numerics/blas_threads.hpp)

configure_file(src/rota/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/rota/core/version.hpp @ONLY)

# One library holds all the physics and I/O; the program and the tests link it.
file(GLOB_RECURSE ROTA_LIB_SOURCES CONFIGURE_DEPENDS src/rota/*.cpp)
add_library(rota_lib STATIC ${ROTA_LIB_SOURCES})
# GCC 12 at -O3 reports a use-after-free inside Spectra's UpperHessenbergEigen (Eigen's aligned_free,
# inlined): a known false positive of -Wuse-after-free in system headers.
set_source_files_properties(src/rota/hover/aeroelastic_stability.cpp PROPERTIES COMPILE_OPTIONS -Wno-use-after-free)
target_include_directories(rota_lib PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_include_directories(rota_lib PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(rota_lib PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog NLopt::nlopt_cxx
                      ${CHOLMOD_LIBRARY} ${LAPACK_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(rota_lib PUBLIC ROTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB ROTA_APP_SOURCES CONFIGURE_DEPENDS apps/rota/*.cpp)
add_executable(rota ${ROTA_APP_SOURCES})
target_link_libraries(rota PRIVATE rota_lib CLI11::CLI11)

if(ROTA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test program per folder of tests/, its tests labelled by the folder, so that a quick loop
  # runs one kind: ctest -L unit | cli | verification | validation | optimization | layout.
  foreach(kind unit cli verification validation optimization)
    file(GLOB ROTA_TEST_SOURCES CONFIGURE_DEPENDS tests/${kind}/*.cpp)
    add_executable(rota_${kind}_tests ${ROTA_TEST_SOURCES})
    target_include_directories(rota_${kind}_tests PRIVATE tests)
    target_link_libraries(rota_${kind}_tests PRIVATE rota_lib GTest::gtest GTest::gtest_main)
    target_compile_definitions(rota_${kind}_tests PRIVATE
      ROTA_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
      ROTA_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
      ROTA_EXE="$<TARGET_FILE:rota>")
    add_dependencies(rota_${kind}_tests rota)
    gtest_discover_tests(rota_${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${kind})
  endforeach()
  # The source tree's own rules: includes that run down the layers (docs/architecture.md).
  add_test(NAME Layout.IncludesRunDownTheLayers
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(Layout.IncludesRunDownTheLayers PROPERTIES LABELS layout)
  # The shipped results (examples/*/results) against fresh runs (bash scripts/make-results.sh
  # regenerates them).
  foreach(set forward_flight_soft forward_flight_stiff hover_h3 optimization)
    add_test(NAME Regression.ShippedResults.${set}
             COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/regression/check_shipped_results.py
                     $<TARGET_FILE:rota> ${CMAKE_SOURCE_DIR} ${set})
    set_tests_properties(Regression.ShippedResults.${set} PROPERTIES LABELS regression TIMEOUT 600)
  endforeach()
endif()

if(ROTA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB ROTA_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  foreach(src ${ROTA_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE rota_lib benchmark::benchmark)
  endforeach()
endif()

# The parametric free-vibration studies of the composite blades (docs/studies.md).
add_executable(rota_study apps/rota_study/main.cpp)
target_link_libraries(rota_study PRIVATE rota_lib CLI11::CLI11)
