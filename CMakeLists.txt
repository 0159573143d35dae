# Surface_mesh_patch_layout: patch layout of CAD meshes from a feature graph.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_patch_layout VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SMPL_BUILD_EXAMPLES   "Build the examples and the patch_layout tool" ON)
option(SMPL_BUILD_TESTS      "Build the GoogleTest suite" ON)
option(SMPL_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
option(SMPL_WITH_TBB         "Use TBB for CGAL::Parallel_tag when it is found" ON)
option(SMPL_SANITIZE         "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMPL_FUZZ             "Build the libFuzzer target fuzz/fuzz_pipeline (needs clang)" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen 3 is required (Debian: libeigen3-dev)")
endif()

# The package: header-only. Its include directory must come before CGAL's, since it
# extends CGAL's named-parameter list (include/CGAL/STL_Extension/internal/parameters_interface.h).
add_library(Surface_mesh_patch_layout INTERFACE)
add_library(CGAL::Surface_mesh_patch_layout ALIAS Surface_mesh_patch_layout)
target_include_directories(Surface_mesh_patch_layout BEFORE INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Surface_mesh_patch_layout INTERFACE CGAL::CGAL CGAL::Eigen3_support)

if(SMPL_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Surface_mesh_patch_layout INTERFACE CGAL::TBB_support)
    message(STATUS "TBB found: CGAL::Parallel_tag runs in parallel")
  else()
    message(STATUS "TBB not found: CGAL::Parallel_if_available_tag runs sequentially")
  endif()
endif()

if(SMPL_SANITIZE)
  target_compile_options(Surface_mesh_patch_layout INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(Surface_mesh_patch_layout INTERFACE -fsanitize=address,undefined)
endif()

install(DIRECTORY include/ DESTINATION include)

if(SMPL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SMPL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SMPL_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(SMPL_FUZZ)
  add_subdirectory(fuzz)
endif()
