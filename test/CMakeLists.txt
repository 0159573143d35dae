find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable for the library (CGAL translation units are slow to compile).
add_executable(smpl_tests
  test_principal_curvatures.cpp
  test_feature_graph.cpp
  test_smooth_feature_curves.cpp
  test_straightest_geodesic.cpp
  test_patch_layout.cpp
  test_split_along_patch_layout.cpp
  test_unusual_input.cpp
  test_polyhedron.cpp
  test_detect_creases.cpp
  test_creases_in_layout.cpp
  test_refine_tessellation.cpp
  test_cell_geometry.cpp
  test_tool_input.cpp)
# test_tool_input.cpp: the patch_layout tool's reading and repair
# Built as two unity translation units of about equal compile time, one per core of the
# CI machine: each parses the headers and instantiates the pipeline's templates once for
# all its files instead of once per file. The files of a group are one unit, so their
# anonymous namespaces are one: two files of a group must not define the same name at
# file scope. A new file goes into either group (or a third one), under that rule.
set_target_properties(smpl_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(test_principal_curvatures.cpp test_feature_graph.cpp test_straightest_geodesic.cpp
  test_patch_layout.cpp test_unusual_input.cpp test_polyhedron.cpp test_tool_input.cpp
  PROPERTIES UNITY_GROUP smpl_tests_a)
set_source_files_properties(test_smooth_feature_curves.cpp test_split_along_patch_layout.cpp test_detect_creases.cpp
  test_creases_in_layout.cpp test_refine_tessellation.cpp test_cell_geometry.cpp
  PROPERTIES UNITY_GROUP smpl_tests_b)
target_include_directories(smpl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples/patch_layout)
target_link_libraries(smpl_tests PRIVATE CGAL::Surface_mesh_patch_layout GTest::gtest GTest::gtest_main)
target_compile_definitions(smpl_tests PRIVATE SMPL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(smpl_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# The command-line tool, run as a user runs it.
if(SMPL_BUILD_EXAMPLES)
  add_test(NAME tool_runs_on_shipped_part
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:patch_layout> -DDATA=${PROJECT_SOURCE_DIR}/data
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tool_work -P ${CMAKE_CURRENT_SOURCE_DIR}/tool_tests.cmake)
  # its HTML report in a real headless browser (the tool has --html when three.js was found)
  find_program(SMPL_CHROMIUM NAMES chromium chromium-browser)
  if(SMPL_CHROMIUM AND SMPL_THREE_JS AND SMPL_THREE_ORBIT_CONTROLS_JS AND NOT SMPL_SANITIZE)
    add_test(NAME tool_html_report_in_a_browser
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:patch_layout> -DCHROMIUM=${SMPL_CHROMIUM}
                     -DDATA=${PROJECT_SOURCE_DIR}/data -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html_work
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_test.cmake)
    set_tests_properties(tool_html_report_in_a_browser PROPERTIES TIMEOUT 300)
  endif()
endif()
# every public function, built with the warnings of a user's build (see the top level)
if(NOT SMPL_SANITIZE)
  add_executable(every_public_function every_public_function.cpp)
  target_link_libraries(every_public_function PRIVATE CGAL::Surface_mesh_patch_layout)
  target_compile_options(every_public_function PRIVATE ${SMPL_USER_WARNINGS})
  add_test(NAME every_public_function COMMAND every_public_function ${PROJECT_SOURCE_DIR}/data/demo_box.off)
  set_tests_properties(every_public_function PROPERTIES PASS_REGULAR_EXPRESSION
    "6 initial regions, 6 regions grown, 0 creases; graph of the partition: 6 regions; feature graph: 6 regions, 12 edges, 8 nodes.*6 face patches, 12 fillets, 8 node patches; 0 curve pieces not inserted.*coarse tessellation: no; refined: [0-9]+ faces")
endif()

# the examples (not built with SMPL_SANITIZE, see examples/CMakeLists.txt)
if(SMPL_BUILD_EXAMPLES AND NOT SMPL_SANITIZE)
  # the example on a Polyhedron_3 finds the B-rep of demo_box: 6 planes, 12 fillets, 8 corners
  add_test(NAME example_patch_layout_on_polyhedron
           COMMAND patch_layout_on_polyhedron ${PROJECT_SOURCE_DIR}/data/demo_box.off)
  set_tests_properties(example_patch_layout_on_polyhedron PROPERTIES PASS_REGULAR_EXPRESSION
    "6 regions, 12 edges, 8 nodes.*6 face patches, 12 fillets, 8 node patches")
  # the short examples, on demo_box (B-rep: 6 planes, 12 fillets, 8 corners; fillet radius 0.3)
  add_test(NAME example_curvatures_only COMMAND curvatures_only ${PROJECT_SOURCE_DIR}/data/demo_box.off)
  set_tests_properties(example_curvatures_only PROPERTIES PASS_REGULAR_EXPRESSION "largest \\|k_max\\| of a face: [2-4]\\.")
  # without an argument, from any directory: the package's demo part
  add_test(NAME example_curvatures_only_without_argument COMMAND curvatures_only WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_curvatures_only_without_argument PROPERTIES PASS_REGULAR_EXPRESSION "largest \\|k_max\\| of a face: [2-4]\\.")
  add_test(NAME example_whole_pipeline COMMAND whole_pipeline WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_whole_pipeline PROPERTIES PASS_REGULAR_EXPRESSION
    "6 regions, 12 edges \\(0 creases\\), 8 nodes.*6 face patches, 12 fillets, 8 node patches.*area: face patches [0-9.]+, fillets [0-9.]+, node patches")
  add_test(NAME example_feature_graph_only COMMAND feature_graph_only ${PROJECT_SOURCE_DIR}/data/demo_box.off)
  set_tests_properties(example_feature_graph_only PROPERTIES PASS_REGULAR_EXPRESSION "^6 regions, 12 feature edges, 8 nodes")
  add_test(NAME example_layout_from_user_graph COMMAND layout_from_user_graph ${PROJECT_SOURCE_DIR}/data/demo_box.off)
  set_tests_properties(example_layout_from_user_graph PROPERTIES PASS_REGULAR_EXPRESSION
    "user graph: 6 regions, 12 edges, 8 nodes.*6 face patches, 12 fillets, 8 node patches.* 0 curve pieces not inserted")
  if(SMPL_LINKED_EIGEN)
    # every fillet of demo_box: radius 0.3 (within 1 %), convex, between two planes
    add_test(NAME example_fillet_radii COMMAND fillet_radii WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_fillet_radii PROPERTIES
      PASS_REGULAR_EXPRESSION "fillet [0-9]+: radius 0\\.(29[7-9]|30[0-3])[0-9]* \\(convex\\), length [0-9.]+, joins face patch [0-9]+ \\(plane\\) face patch [0-9]+ \\(plane\\)\n"
      FAIL_REGULAR_EXPRESSION "concave|free-form|cylinder\\)|torus|sphere|cone|radius 0\\.(2[0-8]|29[0-6]|30[4-9]|3[1-9])|joins\n|joins face patch [0-9]+ \\(plane\\)\n|crease")
  endif()
endif()

# A project of a CGAL user's consumes the package: from an install prefix with
# find_package(), and as a subdirectory (which builds no tests, examples or benchmarks).
# Each builds one small program (the feature graph of demo_box: 6 regions, 12 edges, 8 nodes).
if(NOT SMPL_SANITIZE)
  foreach(mode find_package subdirectory)
    add_test(NAME consumer_${mode}
             COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
                     -DMODE=${mode} -DCGAL_DIR=${CGAL_DIR} -DMESH=${PROJECT_SOURCE_DIR}/data/demo_box.off
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
    set_tests_properties(consumer_${mode} PROPERTIES PASS_REGULAR_EXPRESSION "6 regions, 12 feature edges, 8 nodes" TIMEOUT 900)
  endforeach()
endif()

# The manual: doxygen without a warning, MathJax in the manual's own folder (offline).
find_program(SMPL_DOXYGEN doxygen)
if(SMPL_DOXYGEN AND NOT SMPL_SANITIZE AND EXISTS /usr/share/javascript/mathjax/MathJax.js)
  add_test(NAME manual_builds_without_warnings
           COMMAND bash ${PROJECT_SOURCE_DIR}/doc/make_manual.sh ${CMAKE_CURRENT_BINARY_DIR}/manual)
endif()
