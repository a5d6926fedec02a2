# vmrn: the metrics (vmrn::metrics, no libtorch: the evaluator anyone can use), and the network
# on libtorch (vmrn::net, only with VMRD_WITH_TORCH). The trainer and predictor land here too.
add_subdirectory(metrics)
if(VMRD_WITH_TORCH)
  add_subdirectory(net)
endif()
