# vmrn: the network's command line (train, predict, bench, report, compare). Only with VMRD_WITH_TORCH.
find_package(CLI11 REQUIRED)
find_package(Torch REQUIRED)  # its imported targets are local to the folder that finds it
add_executable(vmrn main.cpp bench_command.cpp compare_command.cpp predict_command.cpp
                    report_command.cpp train_command.cpp)
vmrd_target_defaults(vmrn)
target_link_libraries(vmrn PRIVATE vmrd_cli_checks vmrn::net vmrn::metrics vmrd::converters
                                   CLI11::CLI11)
install(TARGETS vmrn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
