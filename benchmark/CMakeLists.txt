find_package(benchmark REQUIRED)

# Curvature estimators: ours against CGAL's jet fitting, error and time on analytic meshes.
add_executable(curvature_benchmark curvature_benchmark.cpp)
target_include_directories(curvature_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(curvature_benchmark PRIVATE CGAL::Surface_mesh_patch_layout benchmark::benchmark)

# Every stage of the pipeline on CAD parts (default: the parts in data/).
add_executable(pipeline_benchmark pipeline_benchmark.cpp)
target_include_directories(pipeline_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/benchmark)
target_link_libraries(pipeline_benchmark PRIVATE CGAL::Surface_mesh_patch_layout benchmark::benchmark)
target_compile_definitions(pipeline_benchmark PRIVATE SMPL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Quality against B-rep ground truth on a folder of parts (NAME.off + NAME.gt).
add_executable(score_parts score_parts.cpp)
target_include_directories(score_parts PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(score_parts PRIVATE CGAL::Surface_mesh_patch_layout)
