# vmrn::net: the VMRN network on libtorch (docs in the headers): configs, SSD default boxes,
# matching, multibox loss and detection output, ROI align, OP2L, the relation head, the full
# module, relation training data, augmentation, the data loader over the training tensors,
# checkpoints, the moving average of the weights, the training loop, the predictor, the
# benchmark, the training curves and the report.
# Every file that includes libtorch takes tens of seconds to compile, so the libtorch sources are
# few and grouped by part (ssd.cpp, op2l.cpp, vmrn_model.cpp, data_loader.cpp, checkpoint.cpp,
# trainer.cpp, predictor.cpp, bench.cpp, device.cpp, weight_average.cpp); net_config.cpp,
# augment.cpp, curves.cpp and report.cpp do not include libtorch.
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)
add_library(vmrn_net
  src/augment.cpp
  src/bench.cpp
  src/checkpoint.cpp
  src/curves.cpp
  src/device.cpp
  src/data_loader.cpp
  src/net_config.cpp
  src/op2l.cpp
  src/predictor.cpp
  src/report.cpp
  src/ssd.cpp
  src/trainer.cpp
  src/vmrn_model.cpp
  src/weight_average.cpp)
add_library(vmrn::net ALIAS vmrn_net)
set_target_properties(vmrn_net PROPERTIES EXPORT_NAME net POSITION_INDEPENDENT_CODE ON)
vmrd_target_defaults(vmrn_net)
target_include_directories(vmrn_net PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vmrn_net PUBLIC vmrd::converters vmrn::metrics opencv_core ${TORCH_LIBRARIES}
                               PRIVATE opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
# Installed as the package's "net" component (find_package(vmrd COMPONENTS net)).
install(TARGETS vmrn_net EXPORT vmrnNetTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vmrn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
