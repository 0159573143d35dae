find_package(benchmark REQUIRED)

# Curvature estimators: ours against CGAL's jet fitting, error and time on analytic meshes.
add_executable(curvature_benchmark curvature_benchmark.cpp)
target_include_directories(curvature_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(curvature_benchmark PRIVATE CGAL::Surface_mesh_patch_layout benchmark::benchmark)
