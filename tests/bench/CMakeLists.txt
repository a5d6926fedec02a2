# Benchmarks (Google Benchmark). They print figures and never fail on timing.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "VMRD_BUILD_BENCHMARKS is ON but Google Benchmark was not found: install it "
                      "(Debian: libbenchmark-dev) or configure with -DVMRD_BUILD_BENCHMARKS=OFF")
endif()

# A benchmark program on the test support code (the random annotation generator): linked to
# vmrd_test_support when the tests are built, else built from the same sources.
function(vmrd_add_benchmark name source)
  add_executable(${name} ${source})
  vmrd_target_defaults(${name})
  if(TARGET vmrd_test_support)
    target_link_libraries(${name} PRIVATE vmrd_test_support)
  else()
    target_sources(${name} PRIVATE ../support/big_annotation.cpp ../support/random_annotation.cpp ../support/random_predictions.cpp
                                   ../support/temp_dir.cpp)
    target_link_libraries(${name} PRIVATE vmrn::metrics)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_compile_definitions(${name} PRIVATE
      VMRD_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/fixtures"
      VMRD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  endif()
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
endfunction()

# vmrd_load_bench: loading a dataset (vmrd::load_dataset and every relation graph) against merely
# reading the files' bytes, and the peak memory of loading. Usage at the top of load_bench.cpp.
vmrd_add_benchmark(vmrd_load_bench load_bench.cpp vmrd::core)

# vmrd_validate_bench: validation with and without the image checks. Usage at the top of
# validate_bench.cpp.
vmrd_add_benchmark(vmrd_validate_bench validate_bench.cpp vmrd::validators)

# vmrd_scale_bench: validate, stats, order, copy and fix on one annotation of 100,000 objects in a
# chain and on 20,000 objects with no relations (and the duplicate-object check on 20,000
# identical and gridded boxes), next to reading and parsing the same file. Usage at the top of
# scale_bench.cpp.
vmrd_add_benchmark(vmrd_scale_bench scale_bench.cpp vmrd::validators)

# vmrn_eval_bench: the metrics (vmrn::evaluate) against loading the ground truth and parsing the
# predictions, the whole `vmrd eval --json` path, and its peak memory. Usage at the top of
# eval_bench.cpp.
vmrd_add_benchmark(vmrn_eval_bench eval_bench.cpp vmrn::metrics)

# vmrd_synth_bench: synthetic images per second against JPEG-encoding the same pictures alone.
# Usage at the top of synth_bench.cpp.
add_executable(vmrd_synth_bench synth_bench.cpp)
vmrd_target_defaults(vmrd_synth_bench)
target_link_libraries(vmrd_synth_bench PRIVATE vmrd::scene opencv_imgcodecs opencv_imgproc)

# vmrd_tensors_bench: the time and peak memory of `vmrd export-tensors` on 20,000 generated images.
# Usage at the top of tensors_bench.cpp.
vmrd_add_benchmark(vmrd_tensors_bench tensors_bench.cpp vmrd::tensors vmrd::scene opencv_imgcodecs)

# vmrd_annotator_bench: opening a folder of 10,000 images up to the first image drawn, and
# redrawing an image with 20 boxes and their relations at 1280x960. Usage at the top of
# annotator_bench.cpp.
vmrd_add_benchmark(vmrd_annotator_bench annotator_bench.cpp vmrd::annotator opencv_imgcodecs
                   opencv_imgproc)

# vmrd_render_bench: the software renderer with and without shadows. Usage at the top of
# render_bench.cpp.
add_executable(vmrd_render_bench render_bench.cpp)
vmrd_target_defaults(vmrd_render_bench)
target_link_libraries(vmrd_render_bench PRIVATE vmrd::scene opencv_imgcodecs)
