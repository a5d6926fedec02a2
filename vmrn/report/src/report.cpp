// The run report: evaluation, pictures and the Markdown page. Everything is derived from the
// files of the run, the dataset and the predictions, so the same inputs give the same report.
#include "vmrn/report/report.hpp"
#include "vmrd/number.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/pictures/render.hpp"
#include "vmrn/metrics/predictions.hpp"
#include "vmrn/report/curves.hpp"
#include "vmrn/report/prediction_picture.hpp"

namespace vmrn {

using vmrd::plural;

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A fraction in percent with one decimal, or n/a.
std::string percent_or_na(std::optional<double> v) {
  return v ? vmrd::format_printf("%.1f", 100 * *v) : "n/a";
}

// Seconds as h:mm:ss.
std::string hms(double seconds) {
  const auto total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60, total % 60);
  return buf;
}

// Text for a table cell: '|' would end it.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// A relative link target: the characters that would end or break it, percent-encoded.
std::string link(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '(' || c == ')' || c == '<' || c == '>' || c == '%') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

// A train.json value as text: strings as they are, numbers shortest, arrays joined by ", ".
std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_number()) return vmrd::format_printf("%g", v.get<double>());
  if (v.is_array()) {
    std::string out;
    for (const json& e : v) out += (out.empty() ? "" : ", ") + value_text(e);
    return out.empty() ? "none" : out;
  }
  return v.dump();
}

std::optional<json> read_train_options(const fs::path& run) {
  const fs::path path = run / "train.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  json j = json::parse(vmrd::read_file(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    throw std::runtime_error(path.string() + ": not a JSON object");
  }
  return j;
}

// A grey canvas for an annotation whose image cannot be read: its <size>, else room for its boxes.
cv::Mat grey_canvas(const vmrd::Annotation& a) {
  constexpr int kMax = 10000;
  int width = 0, height = 0;
  if (a.has_size && a.size.width > 0 && a.size.height > 0) {
    width = a.size.width;
    height = a.size.height;
  } else {
    for (const vmrd::Object& o : a.objects) {
      width = std::max(width, static_cast<int>(std::min<double>(kMax, std::ceil(o.box.xmax))) + 20);
      height =
          std::max(height, static_cast<int>(std::min<double>(kMax, std::ceil(o.box.ymax))) + 20);
    }
    width = std::max(width, 320);
    height = std::max(height, 240);
  }
  return cv::Mat(std::min(height, kMax), std::min(width, kMax), CV_8UC3, cv::Scalar(190, 190, 190));
}

std::string model_name(const std::optional<json>& options, const fs::path& run) {
  if (options) {
    const auto it = options->find("config");
    if (it != options->end() && it->is_string()) return it->get<std::string>();
  }
  std::string name = run.lexically_normal().filename().string();
  if (name.empty() || name == ".") name = fs::absolute(run).lexically_normal().filename().string();
  return name.empty() ? "model" : name;
}

// The rows of the "Training" table, from RUN/train.json (`options`) and RUN/metrics.jsonl (`log`),
// added in the table's order by the steps below.
struct TrainingRows {
  const std::optional<json>& options;
  const std::optional<TrainingLog>& log;
  std::vector<std::pair<std::string, std::string>> rows;

  // An option of train.json as text, when it is there and not null.
  std::optional<std::string> option(const char* key) const {
    if (!options) return std::nullopt;
    const auto it = options->find(key);
    if (it == options->end() || it->is_null()) return std::nullopt;
    return value_text(*it);
  }
  void add_option(const std::string& name, const char* key) {
    if (const auto v = option(key)) rows.emplace_back(name, *v);
  }

  // Iterations, training time and speed, from the log.
  void add_log() {
    if (log) {
      if (log->losses.empty()) {
        rows.emplace_back("iterations", "0 (metrics.jsonl has no iteration)");
      } else {
        rows.emplace_back("iterations", std::to_string(log->losses.back().iteration));
        rows.emplace_back("training time", hms(log->losses.back().seconds) + " (h:mm:ss)");
        double sum = 0;
        for (const LossPoint& p : log->losses) sum += p.images_per_second;
        rows.emplace_back(
            "images/s", vmrd::format_printf("%.2f", sum / static_cast<double>(log->losses.size())) +
                            " (mean over the " +
                            plural(log->losses.size(), "iteration", "iterations") + " logged)");
      }
    } else {
      rows.emplace_back("iterations", "n/a (no metrics.jsonl)");
    }
  }

  // Batch, augmentation, learning rate, optimiser, weights and losses' options.
  void add_optimisation() {
    add_option("batch size", "batch_size");
    add_option("seed", "seed");
    add_option("augmentation", "augment");
    // Runs from before --no-rotate turned their images; without augmentation nothing is turned.
    // ... and zoomed out up to twice each side.
    if (option("augment") == std::optional<std::string>("true")) {
      rows.emplace_back("augmentation: quarter turns", option("rotate").value_or("true"));
      const std::string expand = option("max_expand").value_or("2");
      rows.emplace_back(
          "augmentation: zoom-out",
          expand == "1" ? "none" : "up to " + expand + "x each side, half the images");
    }
    if (const auto lr = option("lr")) {
      std::string text = *lr;
      const auto steps = option("lr_steps");
      const auto gamma = option("gamma");
      if (steps && *steps != "none" && gamma) text += ", x " + *gamma + " at iterations " + *steps;
      const auto fractions = option("lr_decay_at");
      if (fractions && *fractions != "none" && gamma)
        text += ", x " + *gamma + " at fractions " + *fractions + " of the run";
      if (log && !log->losses.empty())
        text += "; last " + vmrd::format_printf("%g", log->losses.back().lr);
      rows.emplace_back("learning rate", text);
    }
    // Runs from before --optimizer used SGD.
    const bool adam = option("optimizer") == std::optional<std::string>("adam");
    if (options && options->contains("lr"))
      rows.emplace_back("optimiser", adam ? "AdamW (decoupled weight decay)" : "SGD (Nesterov)");
    add_option(adam ? "beta1 (beta2 0.999)" : "momentum (Nesterov)", "momentum");
    add_option("weight decay", "weight_decay");
    // Runs from before --ema kept no average of the weights.
    if (options && options->contains("lr")) {
      const std::string ema = option("ema").value_or("0");
      rows.emplace_back("weights: moving average",
                        ema == "0" ? "none" : "decay " + ema + " (validation and predict use it)");
    }
    if (const auto warmup = option("warmup")) {
      rows.emplace_back("detector-only warm-up", *warmup + " iterations");
    }
    add_option("rel_data", "rel_data");
    // The relation loss's weights, where it has both kinds of data; runs from before --lambda had
    // 0.5.
    if (options && options->contains("lr") && option("rel_data").value_or("both") == "both") {
      rows.emplace_back("relation loss: online weight (lambda)",
                        option("lambda_by_pairs") == std::optional<std::string>("true")
                            ? "by pairs (each batch's share of online pairs)"
                            : option("lambda").value_or("0.5"));
    }
    add_option("relation_grad", "relation_grad");
  }

  // The model's options: detector, backbone, default boxes, relation head.
  void add_model() {
    add_option("top-down path", "top_down");
    add_option("detector: class head (second look)", "class_head");
    if (option("config") == std::optional<std::string>("compact")) {
      // Runs from before --stem and --stride8-channels: 3x3 convolutions, 64 channels.
      rows.emplace_back("backbone: stem", option("patch_stem") == std::optional<std::string>("true")
                                              ? "one 4x4 convolution of stride 4"
                                              : "3x3 convolutions of stride 2");
      rows.emplace_back("backbone: channels at stride 8",
                        option("stride8_channels").value_or("64"));
      add_option("backbone: convolutions after the stride-4 one", "stride4_convs");
      add_option("backbone: convolutions after the stride-8 one", "stride8_convs");
      add_option("backbone: convolutions after the stride-16 one", "stride16_convs");
    }
    add_option("default boxes: positive from IoU", "match_iou");
    add_option("default boxes: negatives below IoU", "negative_iou");
    // Runs from before --negatives-per-positive and --mu mined 3 and weighed the losses by halves.
    if (options && options->contains("lr")) {
      rows.emplace_back("default boxes: hard negatives per positive",
                        option("negatives_per_positive").value_or("3"));
      rows.emplace_back("loss: detection weight (mu)", option("mu").value_or("0.5"));
    }
    add_option("relation head: spatial masks", "masks");
    add_option("relation head: pair geometry", "geometry");
    add_option("relation head: rate x", "relation_lr_scale");
  }

  // The final losses and the last validation, from the log.
  void add_results() {
    if (log && !log->losses.empty()) {
      const FinalLosses f = final_losses(*log);
      const auto loss = [](std::optional<double> v) {
        return v ? vmrd::format_printf("%.4g", *v) : "n/a";
      };
      rows.emplace_back("final loss: total", loss(f.loss));
      rows.emplace_back("final loss: detection", loss(f.detection));
      rows.emplace_back("final loss: online relation", loss(f.online));
      rows.emplace_back("final loss: offline relation", loss(f.offline));
      if (f.cls) rows.emplace_back("final loss: class head", loss(f.cls));
    }
    if (log && !log->validation.empty()) {
      const ValPoint& v = log->validation.back();
      rows.emplace_back(
          "last validation",
          "iteration " + std::to_string(v.iteration) + " (epoch " + std::to_string(v.epoch) + ", " +
              plural(static_cast<std::size_t>(std::max<std::int64_t>(v.images, 0)), "image",
                     "images") +
              "): mAP " + percent_or_na(v.map) + "%, Rel. " + percent_or_na(v.rel) +
              "%, Obj. Rec. " + percent_or_na(v.obj_recall) + "%, Obj. Prec. " +
              percent_or_na(v.obj_precision) + "%, Img. " + percent_or_na(v.img) + "%");
    }
  }
};

void training_section(std::ostringstream& md, const std::optional<json>& options,
                      const std::optional<TrainingLog>& log, const fs::path& run) {
  md << "## Training\n\n";
  if (!options && !log) {
    md << "Neither " << (run / "train.json").string() << " nor " << (run / "metrics.jsonl").string()
       << " exists: nothing to say about the training.\n\n";
    return;
  }
  TrainingRows t{options, log, {}};
  t.add_option("config", "config");
  t.add_option("training data", "data");
  t.add_log();
  t.add_optimisation();
  t.add_model();
  t.add_results();
  const auto& rows = t.rows;
  md << "| | |\n| --- | --- |\n";
  for (const auto& [name, value] : rows) md << "| " << cell(name) << " | " << cell(value) << " |\n";
  md << "\n";
  if (log && !log->losses.empty()) {
    md << "The final losses are the bias-corrected exponential moving average (alpha "
       << vmrd::format_printf("%g", kLossEmaAlpha)
       << ") of each loss over the log, leaving out iterations where it is 0 (no pairs); its last "
          "100 iterations carry 87% of the weight.\n\n";
  }
}

void results_section(std::ostringstream& md, const Metrics& m, const std::string& model,
                     const ReportOptions& o, const Predictions& predictions) {
  md << "## Results\n\n";
  md << "| Model | mAP (%) | Rel. (%) | Obj. Rec. (%) | Obj. Prec. (%) | Img. (%) |\n";
  md << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  md << "| " << cell(model) << " | " << percent_or_na(m.map) << " | "
     << percent_or_na(m.rel_accuracy) << " | " << percent_or_na(m.obj_recall) << " | "
     << percent_or_na(m.obj_precision) << " | " << percent_or_na(m.img_accuracy) << " |\n\n";
  const char* source = o.relation_threshold                   ? "given for the report"
                       : predictions.relation_score_threshold ? "the predictions file's"
                                                              : "the default";
  md << "Relation score threshold: " << vmrd::format_printf("%g", m.relation_score_threshold)
     << " (" << source
     << "). AP: " << (m.ap_method == ApMethod::voc07 ? "PASCAL VOC 2007 11-point" : "area")
     << ".\n\n";
  md << "Pairs on detections: " << m.tp << " right, " << m.fp << " wrong, of "
     << plural(m.gt_pairs, "ground-truth pair", "ground-truth pairs")
     << "; images entirely right: " << m.images_correct << " of " << m.images << ".";
  if (m.rel_accuracy) {
    md << " Pairs on ground-truth boxes (Rel.): " << m.rel_correct << " right of " << m.rel_pairs
       << ".";
  } else {
    md << " Rel. is n/a: the predictions have no gt_relations.";
  }
  md << "\n\n";

  md << "### Img. by number of objects\n\n";
  if (m.by_object_count.empty()) {
    md << "No images.\n\n";
  } else {
    md << "| objects | images | correct | Img. (%) |\n| ---: | ---: | ---: | ---: |\n";
    for (const ObjectCountAccuracy& c : m.by_object_count) {
      md << "| " << c.objects << " | " << c.images << " | " << c.correct << " | "
         << percent_or_na(c.accuracy) << " |\n";
    }
    md << "\n";
  }

  md << "### AP per class\n\n";
  std::size_t hidden = 0;
  std::ostringstream rows;
  for (const ClassAp& c : m.classes) {
    if (c.ground_truths + c.difficult == 0) {
      ++hidden;
      continue;
    }
    std::string gts = std::to_string(c.ground_truths);
    if (c.difficult > 0) gts += " (+" + std::to_string(c.difficult) + " difficult)";
    rows << "| " << cell(c.name) << " | " << gts << " | " << c.detections << " | "
         << percent_or_na(c.ap) << " |\n";
  }
  if (hidden == m.classes.size()) {
    md << "No class has ground-truth objects in this split.\n\n";
  } else {
    md << "| class | ground truths | detections | AP (%) |\n| --- | ---: | ---: | ---: |\n"
       << rows.str() << "\n";
  }
  if (hidden > 0) {
    md << plural(hidden, "class", "classes") << " without ground truth in the split not shown.\n\n";
  }
}

}  // namespace

ReportResult write_report(const ReportOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.run, ec))
    throw std::runtime_error(o.run.string() + ": no such run folder");

  vmrd::LoadOptions load;
  load.split = o.split;
  const vmrd::Dataset dataset = vmrd::load_dataset(o.data, load);
  const Predictions predictions = read_predictions(o.predictions);
  EvalOptions eval;
  eval.relation_score_threshold = o.relation_threshold;
  eval.source = o.predictions.string();
  eval.split = o.split;
  ReportResult result;
  result.metrics = evaluate(dataset, predictions, eval);
  const Metrics& m = result.metrics;

  const fs::path folder = o.run / "report";
  fs::create_directories(folder);
  vmrd::write_file_atomic(folder / "metrics.json", format_metrics_json(m, 2) + "\n");

  const std::optional<json> options = read_train_options(o.run);
  std::optional<TrainingLog> log;
  if (fs::exists(o.run / "metrics.jsonl", ec)) {
    log = read_training_log(o.run);
    write_training_curves(o.run);
  }

  // The pictures.
  std::map<std::string, const ImagePredictions*> by_id;
  for (const ImagePredictions& p : predictions.images) by_id.emplace(p.id, &p);
  const std::size_t shown = std::min(o.images, dataset.ids.size());
  for (std::size_t k = 0; k < shown; ++k) {
    const std::string& id = dataset.ids[k];
    const vmrd::Annotation& annotation = dataset.annotations[k];
    vmrd::RenderOptions render;
    render.title = id;
    const fs::path image_file = vmrd::image_path(o.data, id);
    const bool exists = fs::exists(image_file, ec);
    cv::Mat image;
    if (exists) image = cv::imread(image_file.string(), cv::IMREAD_COLOR);
    if (image.empty()) {
      render.notes.push_back(image_file.string() +
                             (exists ? ": OpenCV cannot decode it" : ": no such image") +
                             "; drawn on a grey canvas");
      image = grey_canvas(annotation);
    }
    const auto entry = by_id.find(id);
    const ImagePredictions* predicted = entry == by_id.end() ? nullptr : entry->second;
    if (predicted == nullptr) {
      render.notes.push_back(o.predictions.string() + " has no image \"" + id +
                             "\": no predictions drawn");
    }
    std::optional<vmrd::PredictionOverlay> overlay;
    if (predicted != nullptr) {
      overlay =
          prediction_overlay(annotation, *predicted, dataset.classes, m.relation_score_threshold);
    }
    const vmrd::Rendering picture =
        vmrd::render_annotation(image, annotation, render, overlay ? &*overlay : nullptr);
    const fs::path path = folder / (id + ".png");
    vmrd::write_png(path, picture.image);
    result.pictures.push_back(path);
  }

  // The page.
  std::ostringstream md;
  md << "# VMRN run report\n\n";
  md << "Run `" << o.run.string() << "`; dataset `" << o.data.string() << "`, "
     << (o.split.empty() ? std::string("all annotations") : "split `" + o.split + "`") << ": "
     << plural(dataset.ids.size(), "image", "images") << ". Predictions: `"
     << o.predictions.string() << "`.\n\n";
  training_section(md, options, log, o.run);
  results_section(md, m, model_name(options, o.run), o, predictions);
  md << "## Training curves\n\n";
  if (log) {
    md << "![training curves](curves.png)\n\n";
    md << "Left, the training losses on a log scale (thin: as logged; thick: their moving "
          "average); right, the validation metrics as fractions";
    md << (log->validation.empty() ? " (none: the run had no --val)" : "") << ".\n\n";
  } else {
    md << "No curves: the run has no metrics.jsonl.\n\n";
  }
  if (fs::exists(o.run / "bench.txt", ec)) {
    // What `vmrn bench --model RUN > RUN/bench.txt` printed (the main job writes it).
    md << "## Speed\n\n`vmrn bench` (RUN/bench.txt):\n\n```text\n"
       << vmrd::read_file(o.run / "bench.txt");
    md << "```\n\n";
  }
  md << "## Test images\n\n";
  if (shown == 0) {
    md << (dataset.ids.empty() ? "The split has no images.\n" : "No pictures asked for.\n");
  } else {
    md << "The first " << plural(shown, "image", "images") << " of the "
       << (o.split.empty() ? std::string("dataset") : "split") << ". Ground truth: solid boxes "
       << "labelled `#<index> class`, each object in its own colour, with a numbered circle for "
          "its pick layer (1: free to pick now). Predictions with score >= "
       << vmrd::format_printf("%g", m.relation_score_threshold)
       << ": dashed boxes labelled `d<position> class score`, in the colour of the object they "
          "match (grey when they match none). An arrow A -> B means A rests on B, so A is picked "
          "first: solid between ground-truth objects, dashed between predictions. The panel on "
          "the right draws the ground-truth and the predicted relation trees in pick layers; a "
          "cycle is marked in red.\n\n";
    for (std::size_t k = 0; k < shown; ++k) {
      const std::string& id = dataset.ids[k];
      md << "![" << id << "](report/" << link(id) << ".png)\n\n";
    }
  }
  result.report = o.run / "report.md";
  std::string text = md.str();
  while (text.size() >= 2 && text[text.size() - 1] == '\n' && text[text.size() - 2] == '\n') {
    text.pop_back();
  }
  vmrd::write_file_atomic(result.report, text);
  return result;
}

}  // namespace vmrn
