// An exponential moving average of a network's weights over the training steps (the "EMA" of
// detector training): after every optimiser step, average = d * average + (1 - d) * weights. The
// average is a smoother point than the last step's weights, which carry the noise of the latest
// batches, and it is what `vmrn predict` uses when the run kept one (vmrn train --ema).
#pragma once

#include <cstdint>

#include <torch/nn/module.h>

namespace vmrn {

// The decay of the update after `updates` earlier ones: min(decay, (1 + updates) / (10 +
// updates)). The ramp keeps the random initial weights from dominating the early average: the
// first update weighs the weights 0.9, and the window (about 1 / (1 - d) steps) grows with the run
// until it reaches 1 / (1 - decay). decay is in [0, 1).
double average_decay(double decay, std::int64_t updates);

// One update of `average` towards `model`, two instances of the same network (same parameters and
// buffers, by name). Parameters and the batch-norm statistics (buffers named running_mean and
// running_var) are averaged: average = d * average + (1 - d) * model; every other buffer (the
// default boxes, the batch counts) is copied. No gradient is recorded. Throws
// std::invalid_argument when the two modules do not match.
void update_average(torch::nn::Module& average, const torch::nn::Module& model, double d);

// Copies every parameter and buffer of `from` into `to` (the start of an average, and the swap of
// the averaged weights into a network), with the same check.
void copy_weights(torch::nn::Module& to, const torch::nn::Module& from);

}  // namespace vmrn
