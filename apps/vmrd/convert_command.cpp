// vmrd convert: a dataset from one format to another through the library's Dataset. Every
// import gives a Dataset, every export takes one; the report says what the target could not hold.
#include <iostream>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrd/coco.hpp"
#include "vmrd/conversion.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/labelimg.hpp"
#include "vmrd/regrad.hpp"
#include "vmrd/scene_graph.hpp"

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

  return guarded(err, [&] {
    ConversionReport report;
    Dataset ds;
    fs::path images_from;
    std::vector<fs::path> regrad_images;  // --from regrad: each view's rgb.jpg
    // The dispatch on --from: one library call per format.
    if (cmd.from == "vmrd") {
      ds = load_with_progress(cmd.input, cmd.split, cmd.threads);
    } else if (cmd.from == "coco") {
      ds = read_coco(cmd.input, report);
      images_from = cmd.input.has_parent_path() ? cmd.input.parent_path() : fs::path(".");
    } else if (cmd.from == "labelimg") {
      ds = read_labelimg_folder(cmd.input, report);
      images_from = cmd.input;
    } else if (cmd.from == "regrad") {
      // --from regrad: see regrad.hpp
      ds = import_regrad(cmd.input, report, &regrad_images);
    } else {
      return usage("--from " + cmd.from + " cannot be read");
    }

    if (cmd.to == "vmrd") {
      write_vmrd_dataset(ds, cmd.output, cmd.force, images_from, &report);
      std::size_t copied = 0;
      for (std::size_t k = 0; k < regrad_images.size(); ++k) {
        if (regrad_images[k].empty()) continue;
        if (copied == 0) fs::create_directories(cmd.output / "JPEGImages");
        write_file_atomic(image_path(cmd.output, ds.ids[k]), read_file(regrad_images[k]), false);
        ++copied;
      }
      if (copied > 0) {
        sync_folder(cmd.output / "JPEGImages");
        report.notes.push_back("copied " + plural(copied, "image", "images") +
                               " (<scene>/<view>/rgb.jpg) to " +
                               (cmd.output / "JPEGImages").string());
      }
    } else if (cmd.to == "coco") {
      check_output_file(cmd.output, cmd.input, cmd.force);
      write_coco(ds, cmd.output, report);
    } else if (cmd.to == "scene-graph") {
      check_output_file(cmd.output, cmd.input, cmd.force);
      write_scene_graphs(ds, cmd.output, report);
    } else if (cmd.to == "labelimg") {
      write_labelimg_folder(ds, cmd.output, cmd.force, report);
    } else {
      return usage("--to " + cmd.to + " cannot be written");
    }

    std::size_t objects = 0;
    for (const Annotation& a : ds.annotations) objects += a.objects.size();
    out << "wrote " << cmd.output.string() << " (" << cmd.to
        << "): " << plural(ds.annotations.size(), "image", "images") << ", "
        << plural(objects, "object", "objects") << ", "
        << plural(count_relations(ds), "relation", "relations") << "\n";
    for (const std::string& line : report.notes) out << line << "\n";
    for (const std::string& line : report.dropped) err << "dropped: " << line << "\n";
    return kExitOk;
  });
}

CLI::App* add_convert_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<ConvertCommand>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a dataset between VMRD and COCO, LabelImg VOC or scene graphs");
  sub->add_option("--from", cmd->from, "Input format")
      ->required()
      ->check(CLI::IsMember({"vmrd", "coco", "labelimg", "regrad"}));
  sub->add_option("--to", cmd->to, "Output format")
      ->required()
      ->check(CLI::IsMember({"vmrd", "coco", "labelimg", "scene-graph"}));
  sub->add_option("INPUT", cmd->input,
                  "Dataset folder (vmrd, regrad), JSON file (coco) or folder of XML (labelimg)")
      ->required();
  sub->add_option("-o,--output", cmd->output,
                  "Output folder (vmrd, labelimg) or JSON file (coco, scene-graph)")
      ->required();
  sub->add_option("--split", cmd->split, "Only the images of this split (--from vmrd)");
  sub->add_flag("--force", cmd->force, "Write into a non-empty folder or over an existing file");
  sub->add_option("--threads", cmd->threads, "Threads for reading (default: one per core)")
      ->check(cli::whole_number_at_least(0));
  run = [cmd] { return run_convert(*cmd, std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrd::app
