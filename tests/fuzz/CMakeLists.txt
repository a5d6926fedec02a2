# libFuzzer targets for the parsers (VMRD_FUZZ=ON, clang only). vmrd_target_defaults already
# compiles every target with -fsanitize=fuzzer-no-link,address,undefined; the fuzz executables
# add libFuzzer's main. Run them with scripts/fuzz.sh, which copies the seed corpora in corpus/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VMRD_FUZZ needs clang (configure with CXX=clang++)")
endif()

foreach(name annotation coco grasp image_set predictions validate regrad script)
  add_executable(vmrd_${name}_fuzz ${name}_fuzz.cpp)
  vmrd_target_defaults(vmrd_${name}_fuzz)
  # Undefined behaviour in the fuzz target itself aborts (the library's checks are made fatal at
  # run time with UBSAN_OPTIONS=halt_on_error=1, see scripts/fuzz.sh).
  target_compile_options(vmrd_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
                                                   -fno-sanitize-recover=undefined
                                                   -fno-omit-frame-pointer)
  target_link_options(vmrd_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(vmrd_${name}_fuzz PRIVATE vmrd::core)
endforeach()
# The whole validate path on one annotation.
target_link_libraries(vmrd_validate_fuzz PRIVATE vmrd::validators)
# The predictions reader and writer, and the metrics on what it reads.
target_link_libraries(vmrd_predictions_fuzz PRIVATE vmrn::metrics)
# The COCO reader and writer (parse(format(d)) == d).
target_link_libraries(vmrd_coco_fuzz PRIVATE vmrd::conversions)
# The REGRAD reader (parse_regrad_view).
target_link_libraries(vmrd_regrad_fuzz PRIVATE vmrd::conversions)
# The annotator's script mode, run on a copy of the bundled sample.
target_link_libraries(vmrd_script_fuzz PRIVATE vmrd::annotator)
target_compile_definitions(vmrd_script_fuzz PRIVATE
                           VMRD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")

add_custom_target(vmrd_fuzzers DEPENDS vmrd_annotation_fuzz vmrd_coco_fuzz vmrd_grasp_fuzz
                                       vmrd_image_set_fuzz vmrd_predictions_fuzz vmrd_validate_fuzz
                                       vmrd_regrad_fuzz vmrd_script_fuzz)
