# vmrn: the metrics (no libtorch) and the network, trainer and predictor (libtorch) land here.
