# vmrn: the network's command line (train, predict, bench, report). Only with VMRD_WITH_TORCH.
find_package(CLI11 REQUIRED)
find_package(Torch REQUIRED)  # its imported targets are local to the folder that finds it
# The option checks, apart so that tests/apps/vmrn_checks_test.cpp links them without libtorch.
add_library(vmrn_cli_checks STATIC checks.cpp)
vmrd_target_defaults(vmrn_cli_checks)
target_include_directories(vmrn_cli_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vmrn_cli_checks PUBLIC CLI11::CLI11)
add_executable(vmrn main.cpp bench_command.cpp predict_command.cpp report_command.cpp
                    train_command.cpp)
vmrd_target_defaults(vmrn)
target_link_libraries(vmrn PRIVATE vmrn_cli_checks vmrn::net vmrn::metrics vmrd::converters
                                   CLI11::CLI11)
install(TARGETS vmrn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
