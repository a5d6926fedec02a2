// Synthetic VMRD datasets: table-top scenes composed from object models, rendered, and written
// in exact VMRD layout (docs/synthetic-data.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "vmrd/scene/object_model.hpp"
#include "vmrd/scene/object_variants.hpp"
#include "vmrd/scene/raster.hpp"
#include "vmrd/scene/scene.hpp"
#include "vmrd/types.hpp"

namespace vmrd {

// Variants per builtin model that `vmrd synth` uses.
inline constexpr int kSynthVariants = 3;

struct SynthOptions {
  int images = 100;
  std::uint64_t seed = 0;
  std::filesystem::path objects;  // extra or replacing URDF models (empty: the builtin ones)
  ObjectsMode objects_mode = ObjectsMode::add;  // what the models of `objects` do
  // Variants of each builtin model beside it (object_variants.hpp, with kVariantSeed); the
  // models of `objects` are used as they are.
  int variants = kSynthVariants;
  SceneOptions scene;
  int width = 640, height = 480;
  unsigned threads = 0;  // 0: one per core
  bool urdf = false;     // also Scenes/<id>.urdf and Scenes/<id>.camera.json
  bool force = false;    // write into a non-empty output folder
  // Called on the calling thread now and then with (images written, images to write).
  std::function<void(std::size_t, std::size_t)> progress;
  // Asked before each image, from any thread: true stops the run (vmrd::Cancelled is thrown,
  // vmrd/staged_folder.hpp); an exception it throws fails the run like any other. Either way
  // the output is left as it was.
  std::function<bool()> cancelled;
};

// One synthetic image: the scene, the camera, the picture and its annotation.
struct SynthImage {
  Scene scene;
  Camera camera;
  std::vector<unsigned char> jpeg;
  Annotation annotation;  // object k of the scene is annotation.objects[k], <index> k + 1
  std::vector<Grasp> grasps;
  std::vector<double> visible_fraction;  // per object: visible pixels / pixels if alone
  // Scenes composed and thrown away first: no camera showed every object well enough (one almost
  // hidden, or cut by the frame, or without a grasp); the pile did not come to rest in time (or
  // moved when left alone); an object fell off the table.
  int redraws = 0, unsettled = 0, fell_off = 0;
  // Where the time went (seconds; not part of the output): dropping and settling, the support
  // test, and rendering with the view checks. physics_steps: time steps simulated in all.
  struct Timing {
    double settling = 0, relations = 0, rendering = 0;
    long long physics_steps = 0;
  } timing;
};

// Makes image number `number` (0-based) of a dataset: deterministic in (options.seed, number),
// whatever the thread. `composer` holds the model library.
SynthImage synthesize_image(const SceneComposer& composer, const SynthOptions& options,
                            std::size_t number);

// Whether every corner of a grasp (plain image coordinates) lies within the pixels of `box`
// (1-based, inclusive): [xmin - 1, xmax] x [ymin - 1, ymax].
bool grasp_inside(const Grasp& grasp, const Box& box);

// The id of image `number` (0-based): 00001, 00002, ... (wider past 99999 images).
std::string synth_id(std::size_t number, std::size_t images);

struct SynthSummary {
  std::size_t images = 0, objects = 0, relations = 0, difficult = 0, grasps = 0;
  // Scenes composed again (SynthImage): not shown well from any camera, did not settle, an object
  // fell off the table.
  std::size_t redrawn = 0, unsettled = 0, fell_off = 0;
  std::vector<std::string> new_classes;  // classes of `objects` beyond VMRD's 31, as in classes.txt
  std::vector<std::string> notes;  // a temporary of an earlier run removed, or left (StagedFolder)
};

// The models a dataset is made from: load_object_library(options.objects, vmrd_classes(),
// options.objects_mode), with options.variants variants of each builtin model.
std::vector<ObjectModel> synth_library(const SynthOptions& options);

// Writes a complete dataset under `out`: Annotations/, JPEGImages/, ImageSets/Main/{trainval,
// test}.txt (9:1), Grasps/, classes.txt (VMRD's 31 classes, then the new classes of
// options.objects in file-name order), and with options.urdf Scenes/. Refuses a non-empty `out`
// unless options.force. Byte-identical output for equal options, whatever options.threads.
// Whole or nothing: the dataset is written into a temporary folder beside `out`
// (`.OUT.synth-tmp.XXXXXX`) and moved into place once complete (StagedFolder); a failure, an
// exception from options.cancelled or a cancel leaves `out` as it was and no temporary behind.
// With several failing images, the error thrown is the first image's.
SynthSummary synthesize_dataset(const std::filesystem::path& out, const SynthOptions& options);

}  // namespace vmrd
