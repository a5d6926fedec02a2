// vmrd render: a picture of one annotated image, its pick order and relation tree, optionally
// with a model's predictions (docs/cli.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/xml_io.hpp"
#include "vmrn/report/prediction_picture.hpp"

namespace vmrd::app {

int run_render(const RenderCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    vmrn::RenderFileOptions options;
    options.root = cmd.root;
    options.id = cmd.id;
    options.output = cmd.output;
    options.predictions = cmd.pred;
    options.relation_score_threshold = cmd.rel_threshold;
    const vmrn::RenderFileResult result = vmrn::render_to_file(options);
    for (const std::string& w : result.warnings) {
      err << "warning: " << escape_invalid_utf8(w) << "\n";
    }
    out << "wrote " << cmd.output.string() << " (" << result.width << "x" << result.height;
    if (!cmd.pred.empty()) {
      out << "; predictions with score >= " << format_number(result.relation_score_threshold);
    }
    out << ")\n";
    return kExitOk;
  });
}

CLI::App* add_render_command(CLI::App& app, Runner& run) {
  auto cmd = std::make_shared<RenderCommand>();
  auto threshold = std::make_shared<double>(0.5);
  CLI::App* sub = app.add_subcommand(
      "render", "A picture of one image: boxes, pick order, what rests on what, the relation tree");
  sub->add_option("ROOT", cmd->root, "Dataset folder")->required();
  sub->add_option("ID", cmd->id, "Image id (Annotations/ID.xml, JPEGImages/ID.jpg)")->required();
  sub->add_option("-o,--output", cmd->output, "The picture (FILE.png), written atomically")
      ->required();
  sub->add_option("--pred", cmd->pred,
                  "Predictions file (vmrd-predictions): also draw the image's predictions");
  CLI::Option* threshold_opt = sub->add_option(
      "--rel-threshold", *threshold,
      "Predictions drawn: score >= X (default: the file's relation_score_threshold, else 0.5)");
  run = [cmd, threshold, threshold_opt] {
    if (threshold_opt->count() > 0) cmd->rel_threshold = *threshold;
    return run_render(*cmd, std::cout, std::cerr);
  };
  return sub;
}

}  // namespace vmrd::app
