# Builds and runs test/consumer against the package, as ctest's test does:
#   cmake -DSOURCE=<package source> -DWORK=<scratch folder> -DMODE=find_package|subdirectory
#         -DCGAL_DIR=<CGAL's CMake folder> -DMESH=<mesh file> -P consumer.cmake
# find_package: configures the package alone (nothing but the target), installs it into
# WORK/prefix, then the consumer finds it there. subdirectory: the consumer adds the
# package's source tree. The consumer must print the feature graph of MESH.
foreach(var SOURCE WORK MODE MESH)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer.cmake needs -D${var}=...")
  endif()
endforeach()
set(cgal_arg "")
if(CGAL_DIR)
  set(cgal_arg "-DCGAL_DIR=${CGAL_DIR}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/package" -DCMAKE_BUILD_TYPE=Release ${cgal_arg}
      -DSMPL_BUILD_TESTS=OFF -DSMPL_BUILD_EXAMPLES=OFF -DSMPL_BUILD_BENCHMARKS=OFF)
  run(${CMAKE_COMMAND} --install "${WORK}/package" --prefix "${WORK}/prefix")
  if(EXISTS "${WORK}/prefix/include/CGAL/STL_Extension")
    message(FATAL_ERROR "the install put a file into CGAL's own folders: ${WORK}/prefix/include/CGAL/STL_Extension")
  endif()
  run(${CMAKE_COMMAND} -S "${SOURCE}/test/consumer" -B "${WORK}/consumer" -DCMAKE_BUILD_TYPE=Release ${cgal_arg}
      -DSMPL_CONSUME=find_package "-DCMAKE_PREFIX_PATH=${WORK}/prefix")
else()
  run(${CMAKE_COMMAND} -S "${SOURCE}/test/consumer" -B "${WORK}/consumer" -DCMAKE_BUILD_TYPE=Release ${cgal_arg}
      -DSMPL_CONSUME=subdirectory "-DSMPL_SOURCE_DIR=${SOURCE}")
endif()
run(${CMAKE_COMMAND} --build "${WORK}/consumer")
run("${WORK}/consumer/consumer" "${MESH}")
message(STATUS "${run_output}")
