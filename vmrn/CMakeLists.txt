# vmrn: the metrics (vmrn::metrics, no libtorch: the evaluator anyone can use). The network,
# trainer and predictor on libtorch land here too.
add_subdirectory(metrics)
