# Installs the project into a temporary prefix, then configures, builds and runs the consumer
# project against it. Invoked by ctest (tests/CMakeLists.txt) with SOURCE_DIR, BINARY_DIR,
# WORK_DIR and DATA_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix} --component Unspecified)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${DATA_DIR})
if(NOT last_output STREQUAL "8 images, 33 objects, 56 ground-truth pairs\n")
  message(FATAL_ERROR "unexpected output from the consumer: '${last_output}'")
endif()
message(STATUS "consumer built against the installed package: ${last_output}")
