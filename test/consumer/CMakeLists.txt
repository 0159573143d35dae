# A project that uses Surface_mesh_patch_layout as a CGAL user's project would, built by
# test/consumer.cmake in two ways:
#   -DSMPL_CONSUME=find_package   the package from an install prefix (CMAKE_PREFIX_PATH)
#   -DSMPL_CONSUME=subdirectory   the package's source tree (SMPL_SOURCE_DIR) added to this one
cmake_minimum_required(VERSION 3.16)
project(smpl_consumer LANGUAGES CXX)

if(SMPL_CONSUME STREQUAL "find_package")
  find_package(Surface_mesh_patch_layout REQUIRED)
elseif(SMPL_CONSUME STREQUAL "subdirectory")
  add_subdirectory(${SMPL_SOURCE_DIR} smpl)
  # added as a subproject, the package builds nothing of its own unless asked
  foreach(target smpl_tests patch_layout pipeline_benchmark score_parts)
    if(TARGET ${target})
      message(FATAL_ERROR "add_subdirectory() built the package's ${target}; its options must default to OFF")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "SMPL_CONSUME must be find_package or subdirectory")
endif()

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_patch_layout)
