// vmrd convert: a dataset from one format to another through the library's Dataset. Every
// import gives a Dataset, every export takes one; the report says what the target could not hold.
#include <iostream>
#include <optional>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "stop_signals.hpp"
#include "vmrd/conversions/coco.hpp"
#include "vmrd/conversions/conversion.hpp"
#include "vmrd/conversions/labelimg.hpp"
#include "vmrd/conversions/labelstudio.hpp"
#include "vmrd/conversions/regrad.hpp"
#include "vmrd/conversions/scene_graph.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/utf8.hpp"

namespace fs = std::filesystem;

namespace vmrd::app {

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file output: refuses to replace an input, and an existing file without --force.
void check_output_file(const fs::path& out, const fs::path& input, bool force) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (fs::equivalent(out, input, ec)) {
      throw std::runtime_error(out.string() + ": refusing to write over the input");
    }
    if (fs::is_directory(out, ec)) throw std::runtime_error(out.string() + ": is a folder");
    if (!force) {
      throw std::runtime_error(out.string() + ": file exists (use --force to replace it)");
    }
  }
}

std::size_t count_relations(const Dataset& ds) {
  std::size_t n = 0;
  for (const Annotation& a : ds.annotations) n += relation_pairs(a).size();
  return n;
}

}  // namespace

int run_convert(const ConvertCommand& cmd, std::ostream& out, std::ostream& err) {
  const auto usage = [&](const std::string& what) {
    err << "vmrd convert: " << what << "\nRun with --help for more information.\n";
    return kExitUsage;
  };
  if (cmd.from == cmd.to) return usage("--from and --to are the same format");
  if (cmd.from != "vmrd" && cmd.to != "vmrd") {
    // Through a Dataset any pair would work; one side must be VMRD so that what is lost is said
    // against VMRD's own model.
    return usage("one of --from and --to must be vmrd");
  }
  if (!cmd.split.empty() && cmd.from != "vmrd") return usage("--split applies to --from vmrd");

  // While a folder is written, Ctrl-C and SIGTERM stop it at its next image; the temporary
  // folder is removed and the program then ends as the signal would have ended it. (Elsewhere
  // the signals keep their usual effect: nothing is half-written then.)
  std::optional<StopSignals> stop;
  return guarded(err, [&] {
    ConversionReport report;
    Dataset ds;
    DatasetFiles files;  // what the VMRD folder gets beside the annotations
    fs::path images_from;
    // The dispatch on --from: one library call per format.
    if (cmd.from == "vmrd") {
      ds = load_with_progress(cmd.input, cmd.split, cmd.threads);
    } else if (cmd.from == "coco") {
      // Images: each file_name, relative to the JSON's folder, then a search of that folder.
      ds = read_coco(cmd.input, report, &files);
      images_from = cmd.input.has_parent_path() ? cmd.input.parent_path() : fs::path(".");
    } else if (cmd.from == "labelimg") {
      ds = read_labelimg_folder(cmd.input, report);
      images_from = cmd.input;
    } else if (cmd.from == "labelstudio") {
      // As COCO: each image's path, relative to the JSON's folder, then a search of that folder.
      ds = read_labelstudio(cmd.input, report, &files);
      images_from = cmd.input.has_parent_path() ? cmd.input.parent_path() : fs::path(".");
    } else if (cmd.from == "regrad") {
      // --from regrad: see regrad.hpp (each view's rgb.jpg, where there is one)
      ds = import_regrad(cmd.input, report, &files.images);
    } else {
      return usage("--from " + cmd.from + " cannot be read");
    }

    try {
      if (cmd.to == "vmrd") {
        VmrdWriteOptions options;
        options.force = cmd.force;
        options.images_from = images_from;
        options.files = &files;
        options.cancelled = stop.emplace().callback();
        const VmrdWriteResult written = write_vmrd_dataset(ds, cmd.output, options, &report);
        if (cmd.from == "regrad" && written.images > 0) {
          report.notes.push_back("copied " + plural(written.images, "image", "images") +
                                 " (<scene>/<view>/rgb.jpg) to " +
                                 (cmd.output / "JPEGImages").string());
        }
      } else if (cmd.to == "coco") {
        check_output_file(cmd.output, cmd.input, cmd.force);
        write_coco(ds, cmd.output, report);
      } else if (cmd.to == "labelstudio") {
        // The tasks and, beside them, the labeling config to create the project with.
        const fs::path config = labelstudio_config_path(cmd.output);
        check_output_file(cmd.output, cmd.input, cmd.force);
        check_output_file(config, cmd.input, cmd.force);
        write_labelstudio(ds, cmd.output, report);
        report.notes.insert(report.notes.begin(), "labeling config: " + config.string());
      } else if (cmd.to == "scene-graph") {
        check_output_file(cmd.output, cmd.input, cmd.force);
        write_scene_graphs(ds, cmd.output, report);
      } else if (cmd.to == "labelimg") {
        // A folder too: written whole or not at all, as --to vmrd.
        stop.emplace();  // the LabelImg writer has no stop: a signal waits for the end
        StagedFolder staged(cmd.output, ds.root, cmd.force, "convert");
        write_labelimg_folder(ds, staged.path(), /*force=*/true, report);
        staged.commit();
        report.notes.insert(report.notes.begin(), staged.notes().begin(), staged.notes().end());
      } else {
        return usage("--to " + cmd.to + " cannot be written");
      }
    } catch (const Cancelled&) {
      err << "vmrd convert: interrupted: " << cmd.output.string() << " left as it was\n";
      return stop->end_as_signalled();
    }

    std::size_t objects = 0;
    for (const Annotation& a : ds.annotations) objects += a.objects.size();
    out << "wrote " << cmd.output.string() << " (" << cmd.to
        << "): " << plural(ds.annotations.size(), "image", "images") << ", "
        << plural(objects, "object", "objects") << ", "
        << plural(count_relations(ds), "relation", "relations") << "\n";
    for (const std::string& line : report.notes) out << escape_invalid_utf8(line) << "\n";
    for (const std::string& line : report.dropped) {
      err << "dropped: " << escape_invalid_utf8(line) << "\n";
    }
    if (stop && stop->received() != 0) {  // came after the last image: the output is whole
      out.flush();
      return stop->end_as_signalled();
    }
    return kExitOk;
  });
}

CLI::App* add_convert_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<ConvertCommand>();
  CLI::App* sub = app.add_subcommand("convert",
                                     "Convert a dataset between VMRD and COCO, LabelImg VOC, Label "
                                     "Studio, REGRAD or scene graphs");
  sub->add_option("--from", cmd->from, "Input format")
      ->required()
      ->check(CLI::IsMember({"vmrd", "coco", "labelimg", "labelstudio", "regrad"}));
  sub->add_option("--to", cmd->to, "Output format")
      ->required()
      ->check(CLI::IsMember({"vmrd", "coco", "labelimg", "labelstudio", "scene-graph"}));
  sub->add_option("INPUT", cmd->input,
                  "Dataset folder (vmrd, regrad), JSON file (coco, labelstudio) or folder of XML "
                  "(labelimg)")
      ->required();
  sub->add_option("-o,--output", cmd->output,
                  "Output folder (vmrd, labelimg) or JSON file (coco, labelstudio, scene-graph; "
                  "labelstudio writes its labeling config beside it, STEM.labeling.xml)")
      ->required();
  sub->add_option("--split", cmd->split, "Only the images of this split (--from vmrd)");
  sub->add_flag("--force", cmd->force, "Write into a non-empty folder or over an existing file");
  sub->add_option("--threads", cmd->threads, "Threads for reading (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd] { return run_convert(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app
