# The examples and the tool, built with SMPL_USER_WARNINGS (-Wall -Wextra; -Werror with
# SMPL_WERROR: see the top level).

# The command-line tool that runs the whole job on a mesh file.
add_executable(patch_layout patch_layout/patch_layout.cpp)
target_link_libraries(patch_layout PRIVATE CGAL::Surface_mesh_patch_layout)
target_compile_options(patch_layout PRIVATE ${SMPL_USER_WARNINGS})
# --html embeds three.js and its OrbitControls (Debian's libjs-three) in the page it writes:
# read at build time, never from the network
find_file(SMPL_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(SMPL_THREE_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(SMPL_THREE_JS AND SMPL_THREE_ORBIT_CONTROLS_JS)
  # a translation unit of its own: a change of viewer.js compiles only it
  set(viewer_source ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_scripts.cpp)
  add_custom_command(OUTPUT ${viewer_source}
    COMMAND ${CMAKE_COMMAND} -DOUT=${viewer_source} "-DLIBRARIES=${SMPL_THREE_JS}\;${SMPL_THREE_ORBIT_CONTROLS_JS}"
            -DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/patch_layout/viewer.js -P ${PROJECT_SOURCE_DIR}/cmake/embed_viewer_scripts.cmake
    DEPENDS ${SMPL_THREE_JS} ${SMPL_THREE_ORBIT_CONTROLS_JS} ${CMAKE_CURRENT_SOURCE_DIR}/patch_layout/viewer.js
            ${PROJECT_SOURCE_DIR}/cmake/embed_viewer_scripts.cmake
    COMMENT "embedding three.js and viewer.js")
  target_sources(patch_layout PRIVATE ${viewer_source})
  target_compile_definitions(patch_layout PRIVATE SMPL_HAVE_VIEWER_SCRIPTS)
else()
  message(STATUS "Surface_mesh_patch_layout: no three.js (Debian's libjs-three): the tool is built without --html")
endif()

# The sanitized build (scripts/run.sh sanitize) needs the tool only: the examples run in
# the Release and CGAL 6 builds, and each CGAL translation unit takes minutes under ASan.
if(SMPL_SANITIZE)
  return()
endif()

# The pipeline on a Polyhedron_3: the functions are generic.
add_executable(patch_layout_on_polyhedron patch_layout_on_polyhedron.cpp)
target_link_libraries(patch_layout_on_polyhedron PRIVATE CGAL::Surface_mesh_patch_layout)
target_compile_options(patch_layout_on_polyhedron PRIVATE ${SMPL_USER_WARNINGS})

# Short programs to copy from, one per use.
foreach(example curvatures_only feature_graph_only layout_from_user_graph whole_pipeline)
  add_executable(${example} Surface_mesh_patch_layout/${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Surface_mesh_patch_layout)
  target_compile_definitions(${example} PRIVATE SMPL_EXAMPLE_MESH="${PROJECT_SOURCE_DIR}/data/demo_box.off")
  target_compile_options(${example} PRIVATE ${SMPL_USER_WARNINGS})
endforeach()

# What each cell is (fit_cell_geometry() needs Eigen)
if(SMPL_LINKED_EIGEN)
  add_executable(fillet_radii Surface_mesh_patch_layout/fillet_radii.cpp)
  target_link_libraries(fillet_radii PRIVATE CGAL::Surface_mesh_patch_layout)
  target_compile_definitions(fillet_radii PRIVATE SMPL_EXAMPLE_MESH="${PROJECT_SOURCE_DIR}/data/demo_box.off")
  target_compile_options(fillet_radii PRIVATE ${SMPL_USER_WARNINGS})
endif()
