// Builds an untrained compact network from the installed vmrn::net, runs it on one blank image
// and prints its default boxes, its shared map and whether the detection output kept at most 100.
#include <iostream>

#include <torch/torch.h>

#include "vmrn/net/net_config.hpp"
#include "vmrn/net/vmrn_model.hpp"

int main() {
  torch::manual_seed(0);
  vmrn::Vmrn net(vmrn::make_config("compact", 5, 64));
  net->eval();
  torch::NoGradGuard no_grad;
  const vmrn::VmrnOutput out = net->forward(torch::zeros({1, 3, 64, 64}));
  const std::vector<vmrn::Detections> detections = net->detect(out);
  std::cout << "compact at 64 pixels: " << net->priors().size(0) << " default boxes, shared map "
            << out.shared().sizes() << ", "
            << (detections.size() == 1 && detections[0].scores.size(0) <= 100 ? "detections ok"
                                                                              : "detections wrong")
            << "\n";
  return 0;
}
