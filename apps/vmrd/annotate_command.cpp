// vmrd annotate: the annotator's window, or its script mode (docs/annotator.md).
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/annotator/disagreements.hpp"
#include "vmrd/annotator/labeling.hpp"
#include "vmrd/annotator/proposals.hpp"
#include "vmrd/annotator/review.hpp"
#include "vmrd/annotator/script.hpp"
#include "vmrd/annotator/session.hpp"
#include "vmrd/file_io.hpp"
#include "vmrn/metrics/predictions.hpp"
#if VMRD_WITH_GUI
#include "vmrd/annotator/window.hpp"
#endif

namespace vmrd::app {

namespace {

std::string id_list(const std::vector<annotator::RecoveredImage>& images) {
  std::string out;
  for (std::size_t k = 0; k < images.size() && k < 10; ++k) out += (k ? ", " : "") + images[k].id;
  if (images.size() > 10) out += ", ...";
  return out;
}

bool has_display() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

// "2 open findings in 2 images, 1 resolved": the queue's counts.
std::string review_counts(const annotator::ReviewQueue& queue) {
  return plural(queue.open_count(), "open finding", "open findings") + " in " +
         plural(queue.images_open(), "image", "images") + ", " +
         std::to_string(queue.resolved_count()) + " resolved";
}

// The queues and proposals' files (empty: none).
struct AnnotateFiles {
  std::filesystem::path review;       // --review FINDINGS.json
  std::filesystem::path pred;         // --pred PRED.json
  std::filesystem::path review_pred;  // --review-pred PRED.json
  double min_score = annotator::kDefaultMinScore;
  std::optional<std::string> hotlist;  // --classes-hotlist pen,cup (none: the remembered one)
};

// The hotlist of --classes-hotlist (checked against the class list, then remembered in
// ROOT/.vmrd-annotate/hotlist.txt), else the remembered one.
std::vector<std::string> session_hotlist(const annotator::Session& session,
                                         const std::optional<std::string>& flag) {
  if (!flag) return annotator::read_hotlist(session.root(), session.classes());
  std::vector<std::string> hotlist;
  try {
    hotlist = annotator::parse_hotlist(*flag, session.classes());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("vmrd annotate: --classes-hotlist: ") + e.what());
  }
  annotator::write_hotlist(session.root(), hotlist);
  return hotlist;
}

// run_annotate, with the review queue, the proposals and the label-error ranking of `files`.
int run_annotate_review(const AnnotateCommand& cmd, const AnnotateFiles& files, std::ostream& out,
                        std::ostream& err);

}  // namespace

int run_annotate(const AnnotateCommand& cmd, std::ostream& out, std::ostream& err) {
  return run_annotate_review(cmd, {}, out, err);
}

namespace {

int run_annotate_review(const AnnotateCommand& cmd, const AnnotateFiles& files, std::ostream& out,
                        std::ostream& err) {
  const std::filesystem::path& review = files.review;
  return guarded(err, [&]() -> int {
    if (cmd.script.empty() && !has_display()) {
      err << "vmrd annotate: no display (DISPLAY is not set): run it on a desktop, or use "
             "--script FILE without one\n";
      return kExitUsage;
    }
    // The script is read and checked before the dataset is touched.
    std::vector<annotator::ScriptCommand> commands;
    if (!cmd.script.empty()) {
      commands = annotator::parse_script(read_file(cmd.script), cmd.script.string());
    }
    // The predictions files are read before the dataset is touched too.
    std::optional<vmrn::Predictions> pred, review_pred;
    if (!files.pred.empty()) pred = vmrn::read_predictions(files.pred);
    if (!files.review_pred.empty()) {
      review_pred =
          files.review_pred == files.pred ? *pred : vmrn::read_predictions(files.review_pred);
    }
    annotator::SessionOptions options;
    options.autosave_interval =
        std::chrono::milliseconds(static_cast<long long>(cmd.autosave * 1000.0 + 0.5));
    options.journal = !cmd.no_journal;
    annotator::Session session(cmd.root, options);
    if (const std::string note = annotator::skipped_images_note(session); !note.empty()) {
      err << "vmrd annotate: " << note << "\n";
    }

    const std::vector<std::string> hotlist = session_hotlist(session, files.hotlist);

    const auto& recovered = session.recovery();
    if (!recovered.empty()) {
      err << "vmrd annotate: the recovery journal (" << cmd.root.string()
          << "/.vmrd-annotate/journal) holds unsaved edits of an earlier session for "
          << plural(recovered.size(), "image", "images") << ": " << id_list(recovered) << "\n";
      if (cmd.recover) {
        err << "vmrd annotate: restored them (unsaved: save to keep them)\n";
        session.restore();
      } else if (cmd.discard_recovery) {
        err << "vmrd annotate: discarded them\n";
        session.discard();
      } else if (!cmd.script.empty()) {
        err << "vmrd annotate: run again with --recover to restore them, or --discard-recovery "
               "to drop them\n";
        session.close();
        return kExitUsage;
      }
    }

    // The review queue: read once the session has the dataset's ids; the session starts at the
    // first image with open findings.
    std::optional<annotator::ReviewQueue> queue;
    if (!review.empty()) {
      queue = annotator::ReviewQueue::read(review, session);
      for (const std::string& note : queue->notes()) err << "vmrd annotate: " << note << "\n";
      err << "vmrd annotate: review: " << review_counts(*queue) << "\n";
      if (const std::optional<std::size_t> first = queue->first_open()) session.go_to(*first);
    }
    // The model proposals (--pred; --review-pred's file when there is no --pred) and the
    // label-error ranking, which starts the session at the worst image unless --review does.
    std::optional<annotator::Proposals> proposals;
    if (pred || review_pred) proposals.emplace(pred ? *pred : *review_pred, files.min_score);
    std::optional<annotator::DisagreementQueue> disagreements;
    if (review_pred) {
      disagreements.emplace(session, *review_pred, files.min_score);
      for (const std::string& note : disagreements->notes()) {
        err << "vmrd annotate: " << note << "\n";
      }
      err << "vmrd annotate: review-pred: "
          << plural(disagreements->ranking().size(), "image", "images")
          << " where the model disagrees with the labels\n";
      if (const std::optional<std::size_t> first = disagreements->first(); first && !queue) {
        session.go_to(*first);
      }
    }

    int status = kExitOk;
    if (!cmd.script.empty()) {
      annotator::ScriptOptions script_options;
      script_options.keep_going = cmd.keep_going;
      script_options.review = queue ? &*queue : nullptr;
      script_options.proposals = proposals ? &*proposals : nullptr;
      script_options.disagreements = disagreements ? &*disagreements : nullptr;
      status =
          annotator::run_script(session, commands, cmd.script.string(), script_options, out, err);
    } else {
#if VMRD_WITH_GUI
      annotator::WindowOptions window;
      window.screenshot_dir = cmd.root;
      window.review = queue ? &*queue : nullptr;
      window.proposals = proposals ? &*proposals : nullptr;
      window.disagreements = disagreements ? &*disagreements : nullptr;
      window.hotlist = hotlist;
      status = annotator::run_window(session, window);
#else
      err << "vmrd annotate: this vmrd was built without the window (VMRD_WITH_GUI=OFF); use "
             "--script FILE\n";
      return kExitUsage;
#endif
    }
    const std::vector<std::string> unsaved = session.modified_ids();
    session.close();
    if (queue) err << "vmrd annotate: review: " << review_counts(*queue) << "\n";
    if (!unsaved.empty() && options.journal) {
      err << "vmrd annotate: " << plural(unsaved.size(), "image has", "images have")
          << " unsaved changes, kept in the recovery journal (" << cmd.root.string()
          << "/.vmrd-annotate/journal)\n";
    }
    return status;
  });
}

}  // namespace

CLI::App* add_annotate_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<AnnotateCommand>();
  CLI::App* sub = app.add_subcommand(
      "annotate", "Relabel boxes, classes and the relationship tree (a window, or --script)");
  sub->add_option("ROOT", cmd->root, "Dataset folder (Annotations/, JPEGImages/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--script", cmd->script, "Run the commands of FILE instead of opening a window")
      ->check(CLI::ExistingFile);
  sub->add_flag("--keep-going", cmd->keep_going,
                "Script mode: run the commands after a refused one (the exit status stays 1)");
  auto* recover = sub->add_flag("--recover", cmd->recover,
                                "Restore the unsaved edits an earlier session left in the journal");
  sub->add_flag("--discard-recovery", cmd->discard_recovery,
                "Drop the unsaved edits an earlier session left in the journal")
      ->excludes(recover);
  sub->add_option("--autosave", cmd->autosave,
                  "Journal unsaved changes this many seconds after they were made (default 30; "
                  "0: after every change)")
      ->check(cli::number_in(0, 86400));
  sub->add_flag("--no-journal", cmd->no_journal,
                "Keep no recovery journal (unsaved changes are lost on a crash; the lock on the "
                "dataset is taken all the same)");
  auto files = std::make_shared<AnnotateFiles>();
  sub->add_option("--review", files->review,
                  "Review the findings of FINDINGS.json (vmrd validate ROOT --json): start at the "
                  "first image with findings, step between them, re-check on save")
      ->check(CLI::ExistingFile);
  sub->add_option("--pred", files->pred,
                  "Show the detections and relations of PRED.json (vmrn predict -o) as proposals "
                  "to accept or reject")
      ->check(CLI::ExistingFile);
  sub->add_option("--min-score", files->min_score,
                  "The score a detection needs to be proposed, or to count as confident for "
                  "--review-pred (default 0.5)")
      ->check(cli::number_in(0, 1));
  sub->add_option("--review-pred", files->review_pred,
                  "Visit the images where the model of PRED.json disagrees with the labels, "
                  "worst first (its detections are proposals too, without --pred)")
      ->check(CLI::ExistingFile);
  sub->add_option("--classes-hotlist", files->hotlist,
                  "Keys 1-9 in the window give the selected box (or the next box) these classes, "
                  "comma-separated, at most 9, each of the class list (remembered for the "
                  "dataset)");
  run = [cmd, files] { return run_annotate_review(*cmd, *files, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app
