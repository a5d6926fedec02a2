// libFuzzer target: the whole validate path on one annotation (with a grasp file and an image
// size), which must never throw or crash on any input. The input's first byte chooses whether a
// grasp file and an image header come along; the rest is split at the first 0xFF 0x00 pair into
// the annotation XML and the grasp text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "vmrd/classes.hpp"
#include "vmrd/validators/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string_view xml = rest, grasps;
  const std::size_t cut = rest.find(std::string_view("\xFF\x00", 2));
  if (cut != std::string_view::npos) {
    xml = rest.substr(0, cut);
    grasps = rest.substr(cut + 2);
  }
  vmrd::validators::AnnotationContext ctx;
  ctx.id = "00001";
  ctx.file = "Annotations/00001.xml";
  ctx.classes = &vmrd::vmrd_classes();
  ctx.grasp_file = "Grasps/00001.txt";
  if (mode & 1) {
    ctx.dataset_has_grasps = true;
    if (mode & 2) ctx.grasp_text = std::string(grasps);
  }
  if (mode & 4) ctx.image = vmrd::ImageHeader{"jpeg", 640, 480, 3};
  try {
    const auto findings = vmrd::validators::validate_annotation_text(xml, ctx);
    for (const auto& f : findings) {
      // Every finding is of a registered check, with its registered severity.
      if (vmrd::validators::check_info(f.code).severity != f.severity) std::abort();
      if (f.file.empty() || f.message.empty()) std::abort();
    }
  } catch (...) {
    std::abort();  // validation reports problems as findings; it never throws on bad input
  }
  return 0;
}
