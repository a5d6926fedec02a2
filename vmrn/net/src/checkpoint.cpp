#include "vmrn/net/checkpoint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace vmrn {

namespace {

constexpr const char* kFormat = "vmrn-checkpoint 1";

// Tensors are read onto `device`: the network's, so that weights and optimiser state stay where
// the network is (a checkpoint written on a GPU loads on the CPU and the other way round).
torch::serialize::InputArchive open(const std::filesystem::path& path,
                                    const c10::Device& device = c10::Device(c10::kCPU)) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string(), device);
    c10::IValue format;
    archive.read("format", format);
    if (!format.isString() || format.toStringRef() != kFormat) throw std::runtime_error("");
  } catch (const std::exception&) {
    throw std::runtime_error(path.string() + ": not a vmrn checkpoint");
  }
  return archive;
}

std::int64_t read_int(torch::serialize::InputArchive& archive, const char* key) {
  c10::IValue v;
  archive.read(key, v);
  return v.toInt();
}

}  // namespace

void save_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                     torch::optim::Optimizer& optimiser, const TrainState& state,
                     VmrnImpl* averaged) {
  torch::serialize::OutputArchive archive, weights, optimiser_state, averaged_weights;
  archive.write("format", c10::IValue(std::string(kFormat)));
  archive.write("config", c10::IValue(to_text(net.config())));
  archive.write("iteration", c10::IValue(state.iteration));
  archive.write("epoch", c10::IValue(static_cast<std::int64_t>(state.epoch)));
  archive.write("position", c10::IValue(static_cast<std::int64_t>(state.position)));
  archive.write("seed", c10::IValue(static_cast<std::int64_t>(state.seed)));
  net.save(weights);
  optimiser.save(optimiser_state);
  archive.write("model", weights);
  archive.write("optimiser", optimiser_state);
  if (averaged != nullptr) {
    averaged->save(averaged_weights);
    archive.write("averaged", averaged_weights);
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  try {
    archive.save_to(temporary.string());
    std::filesystem::rename(temporary, path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(path.string() + ": cannot write the checkpoint: " + e.what());
  }
}

NetConfig read_checkpoint_config(const std::filesystem::path& path) {
  torch::serialize::InputArchive archive = open(path);
  c10::IValue text;
  archive.read("config", text);
  return config_from_text(text.toStringRef());
}

namespace {

// Opens the checkpoint and checks that its config is the network's.
torch::serialize::InputArchive open_for(const std::filesystem::path& path, const VmrnImpl& net) {
  torch::serialize::InputArchive archive = open(path, net.priors().device());
  c10::IValue text;
  archive.read("config", text);
  if (config_from_text(text.toStringRef()) != net.config())
    throw std::runtime_error(path.string() +
                             ": the checkpoint's config differs from the network's");
  return archive;
}

bool has_averaged(torch::serialize::InputArchive& archive) {
  const std::vector<std::string> keys = archive.keys();
  return std::find(keys.begin(), keys.end(), "averaged") != keys.end();
}

// Loads the averaged weights into `net`, or says that the run kept none.
void load_averaged(torch::serialize::InputArchive& archive, const std::filesystem::path& path,
                   VmrnImpl& net) {
  if (!has_averaged(archive))
    throw std::runtime_error(path.string() +
                             ": the checkpoint holds no averaged weights (a run without --ema)");
  torch::serialize::InputArchive weights;
  archive.read("averaged", weights);
  net.load(weights);
}

}  // namespace

bool has_averaged_weights(const std::filesystem::path& path) {
  torch::serialize::InputArchive archive = open(path);
  return has_averaged(archive);
}

void load_weights(const std::filesystem::path& path, VmrnImpl& net, Weights which) {
  torch::serialize::InputArchive archive = open_for(path, net);
  if (which == Weights::averaged || (which == Weights::best && has_averaged(archive))) {
    load_averaged(archive, path, net);
    return;
  }
  torch::serialize::InputArchive weights;
  archive.read("model", weights);
  net.load(weights);
}

TrainState load_checkpoint(const std::filesystem::path& path, VmrnImpl& net,
                           torch::optim::Optimizer& optimiser, VmrnImpl* averaged) {
  torch::serialize::InputArchive archive = open_for(path, net);
  torch::serialize::InputArchive weights, optimiser_state;
  archive.read("model", weights);
  archive.read("optimiser", optimiser_state);
  net.load(weights);
  optimiser.load(optimiser_state);
  if (averaged != nullptr) load_averaged(archive, path, *averaged);
  TrainState state;
  state.iteration = read_int(archive, "iteration");
  state.epoch = static_cast<std::uint64_t>(read_int(archive, "epoch"));
  state.position = static_cast<std::uint64_t>(read_int(archive, "position"));
  state.seed = static_cast<std::uint64_t>(read_int(archive, "seed"));
  return state;
}

Vmrn load_run_network(const std::filesystem::path& run, Weights which, const c10::Device& device) {
  const std::filesystem::path checkpoint = run / "checkpoint.pt";
  Vmrn net(read_checkpoint_config(checkpoint));
  load_weights(checkpoint, *net, which);
  net->to(device);
  return net;
}

Weights weights_named(const std::string& name) {
  if (name == "best") return Weights::best;
  if (name == "trained") return Weights::trained;
  if (name == "averaged") return Weights::averaged;
  throw std::invalid_argument("weights are best, trained or averaged, not '" + name + "'");
}

}  // namespace vmrn
