#include "commands.hpp"
#include "progress.hpp"
#include "vmrd/dataset.hpp"

namespace vmrd::app {

Dataset load_with_progress(const std::filesystem::path& root, const std::string& split,
                           unsigned threads) {
  Progress progress("reading annotations");
  LoadOptions options;
  options.split = split;
  options.threads = threads;
  options.progress = progress.callback();
  return load_dataset(root, options);
}

}  // namespace vmrd::app
