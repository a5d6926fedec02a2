# vmrn: the metrics (vmrn::metrics, no libtorch: the evaluator anyone can use), the run report,
# training curves and comparisons (vmrn::report, no libtorch), and the network on libtorch
# (vmrn::net, only with VMRD_WITH_TORCH).
add_subdirectory(metrics)
add_subdirectory(report)
if(VMRD_WITH_TORCH)
  add_subdirectory(net)
endif()
