// The options of a run as train.json holds them, and back (trainer.cpp writes and resumes runs).
#pragma once

#include <nlohmann/json.hpp>

#include "vmrn/net/trainer.hpp"

namespace vmrn {

// The options that define the run (not the stopping criteria, threads or callback).
nlohmann::ordered_json options_json(const TrainOptions& o);
// train.json's options over `resume`'s (which give the stopping criteria, threads, callback and
// out); keys that older runs lack take the values those runs trained with. Throws
// nlohmann::json::exception for a torn or mistyped file.
TrainOptions options_from_json(const nlohmann::ordered_json& j, const TrainOptions& resume);

}  // namespace vmrn
