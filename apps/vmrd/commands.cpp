#include "commands.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <ostream>

#include "terminal.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/stats.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::app {

namespace {

using ordered_json = nlohmann::ordered_json;

// Runs a command body, turning input errors into exit code 2 and a message on stderr.
template <typename F>
int guarded(std::ostream& err, F&& body) {
  try {
    return body();
  } catch (const ParseError& e) {
    err << e.what() << "\n";
  } catch (const CycleError& e) {
    err << e.what() << "\n";
  } catch (const std::exception& e) {
    err << e.what() << "\n";
  }
  return kExitUsage;
}

Dataset load(const std::filesystem::path& root, const std::string& split, unsigned threads) {
  Progress progress("reading annotations");
  LoadOptions options;
  options.split = split;
  options.threads = threads;
  options.progress = progress.callback();
  return load_dataset(root, options);
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

int run_stats(const StatsCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const Dataset ds = load(cmd.root, cmd.split, cmd.threads);
    const DatasetStats s = compute_stats(ds);
    if (cmd.json) {
      ordered_json j;
      j["root"] = cmd.root.string();
      j["split"] = cmd.split.empty() ? ordered_json(nullptr) : ordered_json(cmd.split);
      j["images"] = s.images;
      j["objects"] = s.objects;
      j["difficult"] = s.difficult;
      j["relations"] = s.relations;
      j["images_with_cycles"] = s.images_with_cycles;
      ordered_json per_class = ordered_json::object();
      for (const auto& [name, count] : s.objects_per_class) per_class[name] = count;
      j["objects_per_class"] = per_class;
      ordered_json per_image = ordered_json::object();
      for (auto [objects, images] : s.objects_per_image)
        per_image[std::to_string(objects)] = images;
      j["objects_per_image"] = per_image;
      ordered_json layers = ordered_json::object();
      for (auto [count, images] : s.pick_layers) layers[std::to_string(count)] = images;
      j["pick_layers_per_image"] = layers;
      j["splits"] = ordered_json::object();
      for (const auto& [name, ids] : ds.splits) j["splits"][name] = ids.size();
      out << j.dump(2) << "\n";
      return kExitOk;
    }
    out << "dataset    " << cmd.root.string()
        << (cmd.split.empty() ? "" : " (split " + cmd.split + ")") << "\n";
    out << "images     " << s.images << "\n";
    out << "objects    " << s.objects << " (" << s.difficult << " difficult)\n";
    out << "relations  " << s.relations << " (distinct parent -> child pairs)\n";
    if (s.images_with_cycles > 0) {
      out << "cycles     " << plural(s.images_with_cycles, "image has", "images have")
          << " relations that form a cycle\n";
    }
    if (!ds.splits.empty()) {
      out << "splits    ";
      for (const auto& [name, ids] : ds.splits) out << " " << name << " " << ids.size();
      out << "\n";
    }
    out << "\nobjects per image\n";
    for (auto [objects, images] : s.objects_per_image) {
      out << "  " << std::setw(3) << objects << "  " << std::setw(6) << images << "  "
          << std::string(
                 std::min<std::size_t>(50, images * 50 / std::max<std::size_t>(1, s.images)), '#')
          << "\n";
    }
    out << "\npick layers per image (1 = everything can be picked at once)\n";
    for (auto [count, images] : s.pick_layers) {
      out << "  " << std::setw(3) << count << "  " << std::setw(6) << images << "\n";
    }
    out << "\nobjects per class\n";
    std::size_t empty = 0;
    for (const auto& [name, count] : s.objects_per_class) {
      if (count == 0) {
        ++empty;
        continue;
      }
      bool known = class_position(ds.classes, name) >= 0;
      out << "  " << std::left << std::setw(20) << name << std::right << std::setw(7) << count
          << (known ? "" : "  (not in the class list)") << "\n";
    }
    if (empty > 0) out << "  (" << plural(empty, "class has", "classes have") << " no objects)\n";
    return kExitOk;
  });
}

int run_order(const OrderCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    list_annotation_ids(cmd.root);  // a clear error when ROOT is not a dataset
    const std::filesystem::path path = annotation_path(cmd.root, cmd.id);
    const Annotation ann = read_annotation(path);
    std::vector<std::vector<int>> layers;
    std::vector<int> sequence;
    try {
      layers = pick_layers(ann);
      sequence = pick_sequence(ann, cmd.target);
    } catch (const CycleError& e) {
      err << path.string() << ": " << e.what() << "\n";
      return kExitUsage;
    } catch (const std::invalid_argument& e) {
      err << path.string() << ": " << e.what() << "\n";
      return kExitUsage;
    }
    if (cmd.json) {
      ordered_json j;
      j["layers"] = layers;
      j["sequence"] = sequence;
      out << j.dump() << "\n";
      return kExitOk;
    }
    auto label = [&](int index) {
      const Object* o = ann.find(index);
      return std::to_string(index) + " (" + (o ? class_key(o->name) : "?") + ")";
    };
    out << cmd.id << ": " << plural(ann.objects.size(), "object", "objects") << ", "
        << plural(layers.size(), "layer", "layers")
        << " (the objects of a layer can be picked in any order)\n";
    for (std::size_t k = 0; k < layers.size(); ++k) {
      out << "  layer " << k + 1 << ":";
      for (std::size_t m = 0; m < layers[k].size(); ++m) {
        out << (m == 0 ? " " : ", ") << label(layers[k][m]);
      }
      out << (k == 0 ? "   <- free to pick now" : "") << "\n";
    }
    if (cmd.target) {
      out << "to pick " << label(*cmd.target) << ": ";
      if (sequence.size() == 1) {
        out << "nothing rests on it, pick it now\n";
      } else {
        out << "first pick";
        for (std::size_t m = 0; m + 1 < sequence.size(); ++m) {
          out << (m == 0 ? " " : ", ") << label(sequence[m]);
        }
        out << "\n";
      }
    }
    out << "sequence:";
    for (int idx : sequence) out << " " << idx;
    out << "\n";
    return kExitOk;
  });
}

int run_copy(const CopyCommand& cmd, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const Dataset ds = load(cmd.root, cmd.split, cmd.threads);
    Progress progress("writing");
    CopyOptions options;
    options.force = cmd.force;
    options.progress = progress.callback();
    const CopyResult r = copy_dataset(ds, cmd.out, options);
    out << "copied " << plural(r.annotations, "annotation", "annotations") << ", "
        << plural(r.images, "image", "images") << ", "
        << plural(r.grasp_files, "grasp file", "grasp files") << " and "
        << plural(r.image_sets, "split list", "split lists") << " to " << cmd.out.string() << "\n";
    return kExitOk;
  });
}

}  // namespace vmrd::app
