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

# One library of the project: `vmrd_library(TARGET NAMESPACE EXPORT_NAME SOURCES...)` adds the
# target, its alias NAMESPACE::EXPORT_NAME (used inside the project too), the defaults above, its
# public headers in include/ (installed) and private ones in src/, and installs it in its own
# export set, vmrd_<EXPORT_NAME>Targets, which cmake/vmrdConfig.cmake.in loads as the package's
# component EXPORT_NAME.
function(vmrd_library target namespace export_name)
  add_library(${target} ${ARGN})
  add_library(${namespace}::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name}
                                             POSITION_INDEPENDENT_CODE ON)
  vmrd_target_defaults(${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  endif()
  install(TARGETS ${target} EXPORT vmrd_${export_name}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT vmrd_${export_name}Targets NAMESPACE ${namespace}::
          FILE vmrd_${export_name}Targets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vmrd)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
