// `vmrd stats --plot FILE.png`: the category distribution and the relation statistics of a
// dataset in one picture (as in Fig. 5a of the VMRN paper), drawn with OpenCV's plot module.
#pragma once

#include <filesystem>
#include <string>

#include "vmrd/stats.hpp"

namespace vmrd::app {

// Writes the PNG; throws std::runtime_error naming the file when it cannot.
void write_stats_plot(const DatasetStats& stats, const std::string& title,
                      const std::filesystem::path& file);

}  // namespace vmrd::app
