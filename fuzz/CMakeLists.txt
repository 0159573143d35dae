# libFuzzer target over reading and the whole pipeline (clang only).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SMPL_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_pipeline fuzz_pipeline.cpp)
target_include_directories(fuzz_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/examples/patch_layout)
target_compile_options(fuzz_pipeline PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(fuzz_pipeline PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_pipeline PRIVATE CGAL::Surface_mesh_patch_layout)
