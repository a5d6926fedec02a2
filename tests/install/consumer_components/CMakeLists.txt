# One tiny program per component of the installed package, each in its own folder so that each
# find_package(vmrd COMPONENTS X) must bring everything X needs by itself (imported targets are
# local to the folder that finds them). Run by consumer_test.cmake with DATA_DIR: the output of
# each is compared with what is expected.
cmake_minimum_required(VERSION 3.25)
project(vmrd_consumer_components LANGUAGES CXX)
foreach(component validators conversions tensors pictures scene report)
  add_subdirectory(${component})
endforeach()
