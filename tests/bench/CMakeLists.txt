# Benchmarks (Google Benchmark). They print figures and never fail on timing.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "VMRD_BUILD_BENCHMARKS is ON but Google Benchmark was not found: install it "
                      "(Debian: libbenchmark-dev) or configure with -DVMRD_BUILD_BENCHMARKS=OFF")
endif()

# vmrd_load_bench: loading a dataset (vmrd::load_dataset and every relation graph) against merely
# reading the files' bytes, and the peak memory of loading. Usage at the top of load_bench.cpp.
add_executable(vmrd_load_bench load_bench.cpp)
vmrd_target_defaults(vmrd_load_bench)
if(TARGET vmrd_test_support)
  # Tests are on: reuse their support library (the random annotation generator).
  target_link_libraries(vmrd_load_bench PRIVATE vmrd_test_support)
else()
  # Tests are off (VMRD_BUILD_TESTS=OFF): build the same support sources into the benchmark.
  target_sources(vmrd_load_bench PRIVATE ../support/random_annotation.cpp ../support/temp_dir.cpp)
  target_include_directories(vmrd_load_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(vmrd_load_bench PRIVATE
    VMRD_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/fixtures"
    VMRD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
endif()
target_link_libraries(vmrd_load_bench PRIVATE vmrd::core benchmark::benchmark)

# vmrd_validate_bench: validation with and without the image checks. Usage at the top of
# validate_bench.cpp.
add_executable(vmrd_validate_bench validate_bench.cpp)
vmrd_target_defaults(vmrd_validate_bench)
if(TARGET vmrd_test_support)
  target_link_libraries(vmrd_validate_bench PRIVATE vmrd_test_support)
else()
  target_sources(vmrd_validate_bench PRIVATE ../support/random_annotation.cpp ../support/temp_dir.cpp)
  target_include_directories(vmrd_validate_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(vmrd_validate_bench PRIVATE
    VMRD_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/fixtures"
    VMRD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
endif()
target_link_libraries(vmrd_validate_bench PRIVATE vmrd::validators benchmark::benchmark)
