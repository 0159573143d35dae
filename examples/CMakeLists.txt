# The command-line tool that runs the whole job on a mesh file.
add_executable(patch_layout patch_layout/patch_layout.cpp)
target_link_libraries(patch_layout PRIVATE CGAL::Surface_mesh_patch_layout)

# The sanitized build (scripts/run.sh sanitize) needs the tool only: the examples run in
# the Release and CGAL 6 builds, and each CGAL translation unit takes minutes under ASan.
if(SMPL_SANITIZE)
  return()
endif()

# The pipeline on a Polyhedron_3: the functions are generic.
add_executable(patch_layout_on_polyhedron patch_layout_on_polyhedron.cpp)
target_link_libraries(patch_layout_on_polyhedron PRIVATE CGAL::Surface_mesh_patch_layout)

# Short programs to copy from, one per use.
foreach(example curvatures_only feature_graph_only layout_from_user_graph)
  add_executable(${example} Surface_mesh_patch_layout/${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Surface_mesh_patch_layout)
endforeach()
