# vmrn: the network's command line. report and compare (vmrn::report) are there in every build;
# train, predict and bench need libtorch (VMRD_WITH_TORCH), and say so in a build without it.
find_package(CLI11 REQUIRED)
add_executable(vmrn main.cpp compare_command.cpp report_command.cpp)
vmrd_target_defaults(vmrn)
target_link_libraries(vmrn PRIVATE vmrd_cli vmrn::report CLI11::CLI11)
if(VMRD_WITH_TORCH)
  find_package(Torch REQUIRED)  # its imported targets are local to the folder that finds it
  target_sources(vmrn PRIVATE bench_command.cpp pick_command.cpp predict_command.cpp
                              train_command.cpp)
  target_link_libraries(vmrn PRIVATE vmrn::net vmrd_cli_json)
  target_compile_definitions(vmrn PRIVATE VMRN_WITH_TORCH=1)
  # The precompiled <torch/torch.h> of vmrn::net (vmrn/net/CMakeLists.txt), with its flags (-fPIC).
  target_compile_options(vmrn PRIVATE -fPIC)
  target_precompile_headers(vmrn REUSE_FROM vmrn_net)
else()
  target_sources(vmrn PRIVATE no_torch_commands.cpp)
endif()
install(TARGETS vmrn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
