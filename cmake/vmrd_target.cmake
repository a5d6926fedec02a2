# Settings every target of the project gets: C++20, warnings, and the chosen sanitizers. Applied
# per target (no global flags).
function(vmrd_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                                           $<$<BOOL:${VMRD_WERROR}>:-Werror>)
  # GCC 12 warns falsely about `"literal" + std::string` at -O2/-O3 (GCC bug 105651); with
  # warnings as errors that breaks Release builds of correct code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(VMRD_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${VMRD_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${VMRD_SANITIZE})
  endif()
  if(VMRD_FUZZ)
    # Coverage instrumentation for the fuzzers; the fuzz targets add the fuzzer's main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
