cmake_minimum_required(VERSION 3.24)
project(InformedSearchStudio VERSION 0.1.0
        DESCRIPTION "Informed Search: sample-efficient robot skill learning in movement-parameter space"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(INFOSEARCH_SANITIZE "" CACHE STRING "Sanitizers for every target: address (ASan+UBSan), thread (TSan), or empty")
option(INFOSEARCH_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(INFOSEARCH_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang++)" OFF)
option(INFOSEARCH_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)
# The libraries and executables compile their sources a batch per translation unit (docs/ARCHITECTURE.md "Build
# helpers"): the same third-party headers and template instantiations once per batch, not once per file. OFF builds
# each file alone, the check that each includes what it uses. The tests are one file per executable: not batched.
# Sanitized builds too (docs/build-notes.md has what batching saves).
option(INFOSEARCH_UNITY_BUILD "Compile the libraries' and executables' sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${INFOSEARCH_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
include(CTest) # provides BUILD_TESTING

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(InfosearchTargets)
include(InfosearchCcache) # the precompiled headers' ccache settings
include(InfosearchLinker) # lld or gold rather than GNU ld

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test Concurrent Network)
include(InfosearchOpenCV) # Debian ships no OpenCVConfig.cmake without the whole libopencv-dev
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# EGL is opened at run time (dlopen) only, never linked: see sim/src/egl_context.cpp for why.
find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)

set(INFOSEARCH_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resources)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(hardware)
add_subdirectory(widgets)
add_subdirectory(environments)
add_subdirectory(experiments)
add_subdirectory(app)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

include(packaging/CPackConfig.cmake)
