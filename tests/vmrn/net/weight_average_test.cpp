// The moving average of the weights (vmrn train --ema): the ramp of its decay, the update of
// parameters and batch-norm statistics, the buffers it copies, and the networks it refuses.
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "vmrn/net/weight_average.hpp"

namespace vmrn {
namespace {

// A linear layer, a batch norm and a buffer that is neither (as the default boxes are).
struct SmallImpl : torch::nn::Module {
  explicit SmallImpl(int features = 3)
      : linear(register_module("linear", torch::nn::Linear(features, 2))),
        norm(register_module("norm", torch::nn::BatchNorm1d(2))),
        priors(register_buffer("priors", torch::zeros({4}))) {}
  torch::nn::Linear linear;
  torch::nn::BatchNorm1d norm;
  at::Tensor priors;
};
TORCH_MODULE(Small);

// Every parameter and buffer of `m` set to `value` (the batch count to `count`).
void fill(SmallImpl& m, float value, std::int64_t count) {
  torch::NoGradGuard no_grad;
  for (at::Tensor& p : m.parameters()) p.fill_(value);
  for (const auto& b : m.named_buffers()) {
    if (b.key().find("num_batches_tracked") != std::string::npos)
      b.value().fill_(count);
    else
      b.value().fill_(value);
  }
}

TEST(WeightAverage, DecayRampsUpToTheGivenOne) {
  EXPECT_DOUBLE_EQ(average_decay(0.999, 0), 0.1);  // the first update takes 0.9 of the weights
  EXPECT_DOUBLE_EQ(average_decay(0.999, 1), 2.0 / 11);
  EXPECT_DOUBLE_EQ(average_decay(0.999, 90), 91.0 / 100);
  EXPECT_DOUBLE_EQ(average_decay(0.999, 8990), 0.999);  // (1 + u) / (10 + u) = 0.999 here
  EXPECT_DOUBLE_EQ(average_decay(0.999, 100000), 0.999);
  EXPECT_DOUBLE_EQ(average_decay(0.5, 0), 0.1);
  EXPECT_DOUBLE_EQ(average_decay(0.5, 100), 0.5);
  EXPECT_DOUBLE_EQ(average_decay(0, 7), 0);  // no memory: the average is the weights
}

// Values chosen so that every product and sum is exact in float.
TEST(WeightAverage, UpdateAveragesParametersAndStatisticsAndCopiesTheRest) {
  Small average, model;
  fill(*average, 1.0f, 5);
  fill(*model, 3.0f, 9);
  update_average(*average, *model, 0.75);
  for (const auto& p : average->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), torch::full_like(p.value(), 1.5f))) << p.key();
  EXPECT_TRUE(torch::equal(average->norm->running_mean, torch::full({2}, 1.5f)));
  EXPECT_TRUE(torch::equal(average->norm->running_var, torch::full({2}, 1.5f)));
  EXPECT_TRUE(torch::equal(average->priors, torch::full({4}, 3.0f)));  // copied
  EXPECT_EQ(average->norm->num_batches_tracked.item<std::int64_t>(), 9);
  // The model is left alone, and the average records no gradient.
  for (const at::Tensor& p : model->parameters())
    EXPECT_TRUE(torch::equal(p, torch::full_like(p, 3.0f)));
  for (const at::Tensor& p : average->parameters()) EXPECT_FALSE(p.grad().defined());
  // Decay 0: the average becomes the weights.
  fill(*model, 2.0f, 10);
  update_average(*average, *model, 0);
  for (const at::Tensor& p : average->parameters())
    EXPECT_TRUE(torch::equal(p, torch::full_like(p, 2.0f)));
}

TEST(WeightAverage, CopyTakesEveryParameterAndBuffer) {
  torch::manual_seed(1);
  Small a, b;
  fill(*b, 0.25f, 4);
  copy_weights(*a, *b);
  const auto ab = a->named_buffers(), bb = b->named_buffers();
  for (const auto& p : a->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), b->named_parameters()[p.key()])) << p.key();
  for (const auto& x : ab) EXPECT_TRUE(torch::equal(x.value(), bb[x.key()])) << x.key();
}

TEST(WeightAverage, RefusesNetworksThatDiffer) {
  Small a(3), other(4);
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { update_average(*a, *other, 0.5); }),
            "weight average: the two networks differ at linear.weight");
  EXPECT_EQ(message([&] { copy_weights(*a, *other); }),
            "weight average: the two networks differ at linear.weight");
  torch::nn::Linear lone(3, 2);
  EXPECT_EQ(message([&] { update_average(*a, *lone, 0.5); }),
            "weight average: the two networks have other parameters");
}

}  // namespace
}  // namespace vmrn
