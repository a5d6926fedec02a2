# What the command lines share (vmrd_cli): the exit codes and main's loop (program.hpp), progress
# on a terminal (progress.hpp), the number options' checks (cli_checks.hpp) and the "did you
# mean" suggestions for mistyped subcommands and options (suggest.hpp); and (vmrd_cli_json) JSON
# output that is always valid (json_output.hpp).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(vmrd_cli STATIC cli_checks.cpp program.cpp progress.cpp suggest.cpp)
vmrd_target_defaults(vmrd_cli)
target_include_directories(vmrd_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vmrd_cli PUBLIC CLI11::CLI11 vmrd::core)

add_library(vmrd_cli_json STATIC json_output.cpp)
vmrd_target_defaults(vmrd_cli_json)
target_include_directories(vmrd_cli_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vmrd_cli_json PUBLIC nlohmann_json::nlohmann_json PRIVATE vmrd::core)
