# A tiny project that uses the installed package's network component, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(vmrd_consumer_net LANGUAGES CXX)
find_package(vmrd REQUIRED COMPONENTS net)
add_executable(consumer_net main.cpp)
target_link_libraries(consumer_net PRIVATE vmrn::net)
