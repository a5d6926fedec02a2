cmake_minimum_required(VERSION 3.25)
project(vmrd VERSION 0.1.0 DESCRIPTION "Toolkit for robot manipulation relationship datasets"
        LANGUAGES CXX)

option(VMRD_WERROR "Treat compiler warnings as errors" OFF)
option(VMRD_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VMRD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VMRD_BUILD_APPS "Build the vmrd program" ON)
option(VMRD_BUILD_DOCS_EXAMPLES "Build the examples in docs/" ON)
option(VMRD_WITH_TORCH "Build the network (vmrn::net) and its tests on libtorch" ON)
option(VMRD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
set(VMRD_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(VMRD_UNITY_BUILD "Compile each target's sources in batches (unity build): a clean build in
       a third of the time; OFF compiles file by file (faster edits, and missing includes show)" ON)
set(CMAKE_UNITY_BUILD ${VMRD_UNITY_BUILD})

include(GNUInstallDirs)
include(cmake/vmrd_target.cmake)

find_package(pugixml REQUIRED)

add_subdirectory(vmrd)
add_subdirectory(validators)
add_subdirectory(converters)
add_subdirectory(annotator)
add_subdirectory(vmrn)
if(VMRD_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(VMRD_BUILD_DOCS_EXAMPLES)
  add_subdirectory(docs/examples)
endif()
if(VMRD_BUILD_TESTS OR VMRD_BUILD_BENCHMARKS OR VMRD_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

# find_package(vmrd [COMPONENTS ...]) for consumers: each library is a component in its own
# export set (cmake/vmrd_target.cmake), loaded with what it needs (cmake/vmrdConfig.cmake.in).
include(CMakePackageConfigHelpers)
if(VMRD_WITH_TORCH)
  set(VMRD_PACKAGE_HAS_NET TRUE)
else()
  set(VMRD_PACKAGE_HAS_NET FALSE)
endif()
configure_package_config_file(cmake/vmrdConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/vmrdConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vmrd)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vmrdConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vmrdConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vmrdConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vmrd)
