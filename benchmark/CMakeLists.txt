find_package(benchmark REQUIRED)
# the CGAL peers (jet fitting, VSA, region growing) need Eigen; the package does not
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen 3 is required by the benchmarks (Debian: libeigen3-dev)")
endif()

# Curvature estimators: ours against CGAL's jet fitting, error and time on analytic meshes.
add_executable(curvature_benchmark curvature_benchmark.cpp)
target_include_directories(curvature_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(curvature_benchmark PRIVATE CGAL::Surface_mesh_patch_layout CGAL::Eigen3_support benchmark::benchmark)

# Every stage of the pipeline on CAD parts (default: the parts in data/).
add_executable(pipeline_benchmark pipeline_benchmark.cpp)
target_include_directories(pipeline_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/benchmark ${PROJECT_SOURCE_DIR}/examples/patch_layout)
target_link_libraries(pipeline_benchmark PRIVATE CGAL::Surface_mesh_patch_layout CGAL::Eigen3_support benchmark::benchmark)
target_compile_definitions(pipeline_benchmark PRIVATE SMPL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
if(TARGET patch_layout) # the tool end to end, beside the pipeline
  target_compile_definitions(pipeline_benchmark PRIVATE SMPL_TOOL_PATH="$<TARGET_FILE:patch_layout>")
  add_dependencies(pipeline_benchmark patch_layout)
endif()

# Quality against B-rep ground truth on a folder of parts (NAME.off + NAME.gt).
add_executable(score_parts score_parts.cpp)
target_include_directories(score_parts PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(score_parts PRIVATE CGAL::Surface_mesh_patch_layout CGAL::Eigen3_support)
