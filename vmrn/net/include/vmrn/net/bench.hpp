// `vmrn bench`: the per-image latency of a network at batch 1, split into its three parts, and the
// process's peak memory.
//
// One measurement, for n objects:
// - feature extractor: VmrnImpl::features on one image;
// - detector: VmrnImpl::heads on those maps plus the detection output (score >= 0.01, per-class
//   NMS, at most 100), as vmrn predict runs it;
// - OP2L + relation head: VmrnImpl::relation_scores for n boxes on the shared map: all n (n - 1)
//   ordered pairs, both directions averaged, as vmrn predict runs it on n detections.
// The boxes are fixed pseudo-random boxes (from the seed) of 10% to 40% of the image's side, so
// the relation time depends on n only. Each part is timed `runs` times after `warmup` untimed
// runs, on the same image, and the median is reported (on a GPU, each part ends with a
// synchronisation). The image is the first of the given tensor file, or, without one, a fixed
// pseudo-random image (the detection output's time depends on how many boxes pass its score
// threshold, so a trained network on a real image is the honest measure).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/vmrn_model.hpp"

namespace vmrn {

struct BenchOptions {
  std::vector<int> objects = {2, 5, 10};
  int runs = 20;
  int warmup = 3;
  std::uint64_t seed = 0;
  // Each part also on the image flipped left to right, combined as PredictOptions::flip does.
  bool flip = false;
};

struct BenchRow {
  int objects = 0;
  double features_ms = 0, detector_ms = 0, relations_ms = 0;  // medians
  double total_ms() const { return features_ms + detector_ms + relations_ms; }
  double relation_share() const { return total_ms() > 0 ? relations_ms / total_ms() : 0; }
};

struct BenchResult {
  std::vector<BenchRow> rows;  // in the order of options.objects
  std::size_t detections = 0;  // what the detection output kept on the image
  double peak_rss_mb = 0;      // the process's peak resident memory (getrusage)
  std::int64_t parameters = 0;
  int threads = 0;     // libtorch intra-op threads
  std::string device;  // e.g. "cpu", "cuda:0"
  std::string image;   // the image's id, or "pseudo-random"
  bool flip = false;   // BenchOptions::flip
};

// Measures `net` (put in evaluation mode, without gradients) on its device. Throws
// std::invalid_argument for an object count under 2 or over 100, runs under 1 or warmup under 0,
// and for a tensor file whose images are not the network's input size.
BenchResult bench(VmrnImpl& net, const BenchOptions& options,
                  const vmrd::TensorFile* images = nullptr);

// The result as a table for a terminal (docs/cli.md shows it).
std::string format_bench(const BenchResult& result);

}  // namespace vmrn
