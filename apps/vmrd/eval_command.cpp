// vmrd eval: the published metrics of a predictions file on a split (docs/evaluation.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/xml_io.hpp"
#include "vmrn/metrics/metrics.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace vmrd::app {

namespace {

// A fraction as percent with two decimals, right-aligned in `width`; "-" when absent.
std::string percent(std::optional<double> v, int width) {
  char buf[64];
  if (v) {
    std::snprintf(buf, sizeof buf, "%*.2f", width, *v * 100.0);
  } else {
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  }
  return buf;
}

std::string padded(const std::string& s, int width, bool right = false) {
  const auto w = static_cast<std::size_t>(width);
  if (s.size() >= w) return s;
  const std::string pad(w - s.size(), ' ');
  return right ? pad + s : s + pad;
}

void print_table(const vmrn::Metrics& m, const EvalCommand& cmd, std::ostream& out) {
  // Names from the data with \xFF escapes for bytes that are not UTF-8, as in the JSON.
  out << "vmrd eval: " << plural(m.images, "image", "images") << " of split \""
      << escape_invalid_utf8(cmd.split) << "\" in " << escape_invalid_utf8(cmd.root.string())
      << "\n";
  out << "predictions: " << escape_invalid_utf8(cmd.pred.string()) << "; relation score threshold "
      << format_number(m.relation_score_threshold) << "; AP "
      << (m.ap_method == vmrn::ApMethod::voc07 ? "VOC 2007 11-point" : "area under the curve")
      << "\n\n";
  out << "      mAP     Rel.  Obj. Rec.  Obj. Prec.     Img.\n";
  out << percent(m.map, 9) << percent(m.rel_accuracy, 9) << percent(m.obj_recall, 11)
      << percent(m.obj_precision, 12) << percent(m.img_accuracy, 9) << "\n\n";
  out << "pairs on detections: " << m.tp << " right, " << m.fp << " wrong, of " << m.gt_pairs
      << " ground-truth pairs; images entirely right: " << m.images_correct << " of " << m.images
      << "\n";
  if (m.rel_accuracy) {
    out << "pairs on ground-truth boxes (Rel.): " << m.rel_correct << " right of " << m.rel_pairs
        << "\n";
  } else {
    out << "Rel.: - (the predictions have no gt_relations)\n";
  }
  out << "\nAP per class (%)\n";
  int width = 5;
  std::size_t hidden = 0;
  auto shown = [](const vmrn::ClassAp& c) {
    return c.ground_truths + c.difficult + c.detections > 0;
  };
  for (const vmrn::ClassAp& c : m.classes) {
    if (shown(c)) width = std::max(width, static_cast<int>(escape_invalid_utf8(c.name).size()));
  }
  out << "  " << padded("class", width) << "       AP  ground truths  difficult  detections\n";
  for (const vmrn::ClassAp& c : m.classes) {
    if (!shown(c)) {
      ++hidden;
      continue;
    }
    out << "  " << padded(escape_invalid_utf8(c.name), width) << percent(c.ap, 9)
        << padded(std::to_string(c.ground_truths), 15, true)
        << padded(std::to_string(c.difficult), 11, true)
        << padded(std::to_string(c.detections), 12, true) << "\n";
  }
  if (hidden > 0) {
    out << "  (" << plural(hidden, "class", "classes")
        << " with neither ground truth nor detections not shown)\n";
  }
  if (std::any_of(m.classes.begin(), m.classes.end(),
                  [&](const vmrn::ClassAp& c) { return shown(c) && !c.ap; })) {
    out << "  (-: no ground truth that is not difficult: left out of the mAP)\n";
  }
  out << "\nImg. by number of ground-truth objects (%)\n";
  out << "  objects  images  correct     Img.\n";
  for (const vmrn::ObjectCountAccuracy& c : m.by_object_count) {
    out << padded(std::to_string(c.objects), 9, true) << padded(std::to_string(c.images), 8, true)
        << padded(std::to_string(c.correct), 9, true) << percent(c.accuracy, 9) << "\n";
  }
}

}  // namespace

int run_eval(const EvalCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    Dataset dataset = load_with_progress(cmd.root, cmd.split, cmd.threads);
    if (!cmd.classes.empty()) {
      dataset.classes = read_class_file(cmd.classes);
      dataset.has_class_file = true;
    }
    const vmrn::Predictions predictions = vmrn::read_predictions(cmd.pred);
    vmrn::EvalOptions options;
    options.relation_score_threshold = cmd.rel_threshold;
    options.ap = cmd.ap == "area" ? vmrn::ApMethod::area : vmrn::ApMethod::voc07;
    options.source = cmd.pred.string();
    options.split = cmd.split;
    options.threads = cmd.threads;
    const vmrn::Metrics metrics = vmrn::evaluate(dataset, predictions, options);
    if (cmd.json) {
      out << vmrn::format_metrics_json(metrics, 1) << "\n";
    } else {
      print_table(metrics, cmd, out);
    }
    return kExitOk;
  });
}

CLI::App* add_eval_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<EvalCommand>();
  auto threshold = std::make_shared<double>(0.5);
  CLI::App* sub = app.add_subcommand(
      "eval", "The published metrics (mAP, Rel., Obj. Rec., Obj. Prec., Img.) of predictions");
  sub->add_option("ROOT", cmd->root, "Dataset folder (the ground truth)")->required();
  sub->add_option("--split", cmd->split, "The split evaluated (ImageSets/Main/NAME.txt)")
      ->required();
  sub->add_option("--pred", cmd->pred, "Predictions file (vmrd-predictions, version 1)")
      ->required();
  sub->add_flag("--json", cmd->json, "The metrics as one JSON object (fractions, not percent)");
  CLI::Option* threshold_opt = sub->add_option(
      "--rel-threshold", *threshold,
      "Detections kept for the relation metrics: score >= X (default: the file's, else 0.5)");
  sub->add_option("--classes", cmd->classes,
                  "Class list, one name per line (default: ROOT/classes.txt, else the 31 VMRD "
                  "classes); its order is the matching order")
      ->check(CLI::ExistingFile);
  sub->add_option("--ap", cmd->ap, "AP: voc07 (11-point, the reference) or area (VOC 2010+)")
      ->check(CLI::IsMember({"voc07", "area"}));
  sub->add_option("--threads", cmd->threads, "Threads (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd, threshold, threshold_opt] {
    if (threshold_opt->count() > 0) cmd->rel_threshold = *threshold;
    return run_eval(*cmd, std::cout, std::cerr);
  };
  return sub;
}

}  // namespace vmrd::app
