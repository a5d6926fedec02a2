# Installs the project into a temporary prefix, then configures, builds and runs a consumer
# project against it. Invoked by ctest (tests/CMakeLists.txt) with SOURCE_DIR, BINARY_DIR,
# WORK_DIR, CONSUMER (consumer: vmrd::core and vmrn::metrics, run on DATA_DIR; consumer_components:
# one program per component, each found alone; consumer_net: the "net" component) and DATA_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

if(CONSUMER STREQUAL "consumer")
  set(arguments ${DATA_DIR})
  set(expected "8 images, 33 objects, 56 ground-truth pairs\n")
elseif(CONSUMER STREQUAL "consumer_components")
  # Each program is run below; this is what they print, in order.
  string(CONCAT expected "validators: 0 findings\nconversions: 8 images through COCO\n"
                 "tensors: 8 images, 33 objects\npictures: the image at 0,0, the panel at 160\n"
                 "scene: some builtin object models\nreport: 3 averaged values, the last 2.42857\n")
elseif(CONSUMER STREQUAL "consumer_net")
  set(arguments)
  # 8, 4, 2, 1, 1 and 1 cells with 4, 6, 6, 6, 4 and 4 boxes each.
  set(expected "compact at 64 pixels: 390 default boxes, shared map [1, 64, 8, 8], detections ok\n")
else()
  message(FATAL_ERROR "unknown consumer '${CONSUMER}'")
endif()

run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix} --component Unspecified)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/${CONSUMER} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
if(CONSUMER STREQUAL "consumer_components")
  set(outputs "")
  foreach(program validators conversions tensors pictures scene report)
    set(program_arguments)
    if(program STREQUAL "validators" OR program STREQUAL "conversions")
      set(program_arguments ${DATA_DIR})
    elseif(program STREQUAL "tensors")
      set(program_arguments ${DATA_DIR} ${WORK_DIR}/tensors.h5)
    endif()
    run(${WORK_DIR}/build/${program}/use_${program} ${program_arguments})
    string(APPEND outputs "${last_output}")
  endforeach()
  set(last_output "${outputs}")
else()
  run(${WORK_DIR}/build/${CONSUMER} ${arguments})
endif()
if(NOT last_output STREQUAL expected)
  message(FATAL_ERROR "unexpected output from ${CONSUMER}: '${last_output}'")
endif()
message(STATUS "${CONSUMER} built against the installed package: ${last_output}")
