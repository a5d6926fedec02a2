# A tiny project that uses the installed vmrd package, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(vmrd_consumer LANGUAGES CXX)
find_package(vmrd REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vmrd::core vmrn::metrics)
