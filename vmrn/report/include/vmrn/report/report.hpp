// The report of a run (no libtorch): a trained model's predictions on a split scored by the
// published metrics (vmrn::evaluate), with the run's training summary, its curves and pictures of
// the first test images, as a Markdown page in the run folder.
//
// write_report writes, in the run folder RUN:
// - RUN/report.md: the page (below), written atomically;
// - RUN/report/metrics.json: the metrics as `vmrd eval --json` gives them (format_metrics_json,
//   indent 2);
// - RUN/curves.png: the training curves (write_training_curves), when RUN/metrics.jsonl exists;
// - RUN/report/ID.png for the first `images` ids of the split, in split order: the annotation
//   and the image's predictions drawn by vmrd::render_annotation over DATA/JPEGImages/ID.jpg,
//   with the relation score threshold the metrics used. An image that is missing, or that OpenCV
//   cannot decode, does not stop the report: its picture is drawn over a grey canvas of the
//   annotation's <size> (or, without one, just large enough for the boxes), and says so in its
//   panel. An id the predictions file does not mention is drawn without predictions, with a note.
//
// report.md has the sections:
// - a title, the run folder, the dataset, the split, the number of images and the predictions;
// - "Training": from RUN/train.json and RUN/metrics.jsonl when present: config, iterations, batch
//   size, training time (the last logged "seconds", h:mm:ss), images/s (the mean of the logged
//   images_per_second), learning rate and its steps, rel_data, relation_grad, the final losses
//   (final_losses in curves.hpp: the bias-corrected moving average, alpha 0.02, whose last 100
//   iterations weigh 87%), and the last validation when RUN/val.jsonl has one;
// - "Results": the VMRN paper's table (mAP, Rel., Obj. Rec., Obj. Prec., Img., in percent with
//   one decimal, n/a when absent) in one row named after the config, the relation score threshold
//   and where it came from, the pair counts, Img. by number of objects, and the AP of each class
//   that has ground-truth objects;
// - "Training curves": curves.png;
// - "Speed": RUN/bench.txt as it is, when the run folder has one (`vmrn bench` output; the main
//   job writes it);
// - "Test images": the pictures, with a legend of the drawing.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vmrn/metrics/metrics.hpp"

namespace vmrn {

struct ReportOptions {
  std::filesystem::path run;          // the run folder (vmrn train's --out); must exist
  std::filesystem::path data;         // the dataset, in VMRD layout (vmrd/dataset.hpp)
  std::string split;                  // ImageSets/Main/<split>.txt; empty: every annotation
  std::filesystem::path predictions;  // the predictions file (docs/evaluation.md) on that split
  std::size_t images = 6;             // pictures of the first ids of the split
  // Overrides the predictions file's relation_score_threshold (else 0.5), as --rel-threshold.
  std::optional<double> relation_threshold;
};

struct ReportResult {
  std::filesystem::path report;                 // RUN/report.md
  Metrics metrics;                              // as written to RUN/report/metrics.json
  std::vector<std::filesystem::path> pictures;  // RUN/report/ID.png, in split order
};

// Writes the report described above and returns what it wrote. Throws
// std::runtime_error("RUN: no such run folder") when o.run is not a folder (before reading
// anything else); what vmrd::load_dataset throws for the dataset or split (vmrd::ParseError),
// what vmrn::read_predictions throws for the predictions file (vmrd::ParseError, also for an
// empty path), what vmrn::evaluate throws for predictions that do not fit the dataset;
// std::runtime_error naming RUN/train.json when it is not a JSON object; and std::runtime_error
// naming the file when one cannot be written.
ReportResult write_report(const ReportOptions& o);

}  // namespace vmrn
