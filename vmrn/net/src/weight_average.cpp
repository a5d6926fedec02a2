#include "vmrn/net/weight_average.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <torch/torch.h>

namespace vmrn {

namespace {

bool is_batch_statistic(const std::string& name) {
  const auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with("running_mean") || ends_with("running_var");
}

// Calls f(to, from, averaged) for every parameter and buffer of the two modules, matched by
// name; averaged: a parameter or a batch statistic (the rest are copied).
template <typename F>
void for_each_pair(torch::nn::Module& to, const torch::nn::Module& from, F f) {
  const auto to_parameters = to.named_parameters(), from_parameters = from.named_parameters();
  const auto to_buffers = to.named_buffers(), from_buffers = from.named_buffers();
  if (to_parameters.size() != from_parameters.size() || to_buffers.size() != from_buffers.size())
    throw std::invalid_argument("weight average: the two networks have other parameters");
  const auto visit = [&](const auto& to_items, const auto& from_items, bool parameters) {
    for (const auto& item : to_items) {
      const at::Tensor* source = from_items.find(item.key());
      if (source == nullptr || !source->sizes().equals(item.value().sizes()) ||
          source->scalar_type() != item.value().scalar_type())
        throw std::invalid_argument("weight average: the two networks differ at " + item.key());
      f(item.value(), *source, parameters || is_batch_statistic(item.key()));
    }
  };
  visit(to_parameters, from_parameters, true);
  visit(to_buffers, from_buffers, false);
}

}  // namespace

double average_decay(double decay, std::int64_t updates) {
  const double u = static_cast<double>(updates);
  return std::min(decay, (1 + u) / (10 + u));
}

void update_average(torch::nn::Module& average, const torch::nn::Module& model, double d) {
  torch::NoGradGuard no_grad;
  for_each_pair(average, model, [d](at::Tensor to, const at::Tensor& from, bool averaged) {
    if (averaged)
      to.mul_(d).add_(from.detach(), 1 - d);
    else
      to.copy_(from.detach());
  });
}

void copy_weights(torch::nn::Module& to, const torch::nn::Module& from) {
  torch::NoGradGuard no_grad;
  for_each_pair(to, from, [](at::Tensor to_tensor, const at::Tensor& from_tensor, bool) {
    to_tensor.copy_(from_tensor.detach());
  });
}

}  // namespace vmrn
