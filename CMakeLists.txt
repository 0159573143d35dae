# Surface_mesh_patch_layout: patch layout of CAD meshes from a feature graph.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_patch_layout VERSION 0.1.0 LANGUAGES CXX)

# Built on its own, the package builds its tests, examples and benchmarks; added to
# another project with add_subdirectory(), nothing but the target unless asked.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SMPL_TOP_LEVEL ON)
else()
  set(SMPL_TOP_LEVEL OFF)
endif()

if(SMPL_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(SMPL_BUILD_EXAMPLES   "Build the examples and the patch_layout tool" ${SMPL_TOP_LEVEL})
option(SMPL_BUILD_TESTS      "Build the GoogleTest suite (needs GTest)" ${SMPL_TOP_LEVEL})
option(SMPL_BUILD_BENCHMARKS "Build the Google Benchmark harness (needs benchmark, Eigen)" ${SMPL_TOP_LEVEL})
option(SMPL_WITH_TBB         "Use TBB for CGAL::Parallel_tag when it is found" ON)
option(SMPL_WITH_EIGEN       "Link Eigen, which fit_cell_geometry() needs, when it is found" ON)
option(SMPL_SANITIZE         "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMPL_FUZZ             "Build the libFuzzer target fuzz/fuzz_pipeline (needs clang)" OFF)
option(SMPL_WERROR           "Build the examples and the tool, which instantiate the package's headers, with -Werror" OFF)

find_package(CGAL 5.5 REQUIRED)
message(STATUS "Surface_mesh_patch_layout: CGAL ${CGAL_VERSION}")

include(GNUInstallDirs)
set(SMPL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_patch_layout")
# the folder of the package's extension of CGAL's named-parameter list, searched before
# CGAL's include directory (see its parameters_interface.h)
set(SMPL_NAMED_PARAMETERS_DIR "CGAL/Surface_mesh_patch_layout/internal/named_parameters")

# The package: header-only.
add_library(Surface_mesh_patch_layout INTERFACE)
add_library(CGAL::Surface_mesh_patch_layout ALIAS Surface_mesh_patch_layout)
target_include_directories(Surface_mesh_patch_layout BEFORE INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include/${SMPL_NAMED_PARAMETERS_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/${SMPL_NAMED_PARAMETERS_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Surface_mesh_patch_layout INTERFACE cxx_std_17)
target_link_libraries(Surface_mesh_patch_layout INTERFACE CGAL::CGAL)
if(MSVC)
  # no #include_next: the extended list includes CGAL's by its path
  get_target_property(_smpl_cgal_includes CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
  foreach(_dir IN LISTS _smpl_cgal_includes CGAL_INCLUDE_DIRS)
    if(EXISTS "${_dir}/CGAL/STL_Extension/internal/parameters_interface.h")
      target_compile_definitions(Surface_mesh_patch_layout INTERFACE
        "SMPL_CGAL_PARAMETERS_INTERFACE=<${_dir}/CGAL/STL_Extension/internal/parameters_interface.h>")
      break()
    endif()
  endforeach()
endif()

set(SMPL_LINKED_TBB OFF)
if(SMPL_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Surface_mesh_patch_layout INTERFACE CGAL::TBB_support)
    set(SMPL_LINKED_TBB ON)
    message(STATUS "TBB found: CGAL::Parallel_tag runs in parallel")
  else()
    message(STATUS "TBB not found: CGAL::Parallel_if_available_tag runs sequentially")
  endif()
endif()

# Eigen: the surface fits of fit_cell_geometry() (the rest of the package does without)
set(SMPL_LINKED_EIGEN OFF)
if(SMPL_WITH_EIGEN)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  include(CGAL_Eigen3_support)
  if(TARGET CGAL::Eigen3_support)
    target_link_libraries(Surface_mesh_patch_layout INTERFACE CGAL::Eigen3_support)
    set(SMPL_LINKED_EIGEN ON)
    message(STATUS "Eigen found: fit_cell_geometry() is available")
  else()
    message(STATUS "Eigen not found: fit_cell_geometry() is not available")
  endif()
endif()

if(SMPL_SANITIZE)
  # the project's own builds only, not the installed target
  target_compile_options(Surface_mesh_patch_layout INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>)
  target_link_options(Surface_mesh_patch_layout INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()

# Installation: the headers (the named-parameter list inside the package's own folder, never
# over CGAL's file) and a CMake package, so that find_package(Surface_mesh_patch_layout)
# gives the target CGAL::Surface_mesh_patch_layout.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_patch_layout EXPORT Surface_mesh_patch_layoutTargets)
install(EXPORT Surface_mesh_patch_layoutTargets NAMESPACE CGAL:: DESTINATION ${SMPL_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/Surface_mesh_patch_layoutConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_patch_layoutConfig.cmake INSTALL_DESTINATION ${SMPL_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_patch_layoutConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_patch_layoutConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_patch_layoutConfigVersion.cmake
        DESTINATION ${SMPL_INSTALL_CMAKEDIR})

# The programs that instantiate the package's headers as a user's code does (the examples,
# the tool, test/every_public_function.cpp) are built with the warnings a user may turn on,
# as errors with SMPL_WERROR.
set(SMPL_USER_WARNINGS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(SMPL_USER_WARNINGS -Wall -Wextra)
  if(SMPL_WERROR)
    list(APPEND SMPL_USER_WARNINGS -Werror)
  endif()
endif()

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
