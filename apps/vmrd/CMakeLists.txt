find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(vmrd main.cpp common.cpp annotate_command.cpp convert_command.cpp copy_command.cpp eval_command.cpp export_tensors_command.cpp fix_command.cpp order_command.cpp render_command.cpp split_command.cpp
                    stats_command.cpp synth_command.cpp validate_command.cpp)
# Ctrl-C and SIGTERM for the writers of new dataset folders (synth, convert).
target_sources(vmrd PRIVATE stop_signals.cpp)
vmrd_target_defaults(vmrd)
target_link_libraries(vmrd PRIVATE vmrd_cli vmrd_cli_json vmrd::core vmrd::validators vmrn::metrics vmrn::report vmrd::conversions vmrd::tensors vmrd::pictures vmrd::scene CLI11::CLI11 nlohmann_json::nlohmann_json
                                   ${OpenCV_LIBS})
target_link_libraries(vmrd PRIVATE vmrd::annotator)
if(TARGET vmrd::annotator_window)
  target_link_libraries(vmrd PRIVATE vmrd::annotator_window)
  target_compile_definitions(vmrd PRIVATE VMRD_WITH_GUI=1)
endif()
install(TARGETS vmrd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
