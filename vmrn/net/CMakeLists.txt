# vmrn::net: the VMRN network on libtorch (docs in the headers): configs, SSD default boxes,
# matching, multibox loss and detection output, ROI align, OP2L, the relation head, the full
# module, relation training data, augmentation, the data loader over the training tensors,
# checkpoints, the moving average of the weights, the training loop, the predictor, the
# benchmark (the training curves and the report are vmrn::report).
# Every file that includes libtorch takes tens of seconds to compile, so the libtorch sources are
# few and grouped by part (ssd.cpp, op2l.cpp, vmrn_model.cpp, data_loader.cpp, checkpoint.cpp,
# trainer.cpp, predictor.cpp, bench.cpp, device.cpp, weight_average.cpp); net_config.cpp,
# augment.cpp and train_options.cpp do not include libtorch. The libtorch sources share a
# precompiled <torch/torch.h> (the three without libtorch skip it, so that they stay without
# it); vmrn_net_tests has its own
# (tests/CMakeLists.txt): an executable's flags differ from a library's -fPIC, so it cannot
# reuse this one.
find_package(Torch REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)
vmrd_library(vmrn_net vmrn net
  src/augment.cpp
  src/bench.cpp
  src/checkpoint.cpp
  src/device.cpp
  src/data_loader.cpp
  src/net_config.cpp
  src/op2l.cpp
  src/predictor.cpp
  src/ssd.cpp
  src/train_options.cpp
  src/trainer.cpp
  src/vmrn_model.cpp
  src/weight_average.cpp)
target_link_libraries(vmrn_net PUBLIC vmrd::tensors vmrn::metrics vmrn::report opencv_core
                                      ${TORCH_LIBRARIES}
                               PRIVATE opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
target_precompile_headers(vmrn_net PRIVATE <torch/torch.h>)
set_source_files_properties(src/augment.cpp src/net_config.cpp src/train_options.cpp PROPERTIES
                            SKIP_PRECOMPILE_HEADERS ON)
