// libFuzzer target: vmrd::parse_coco on arbitrary bytes, and format_coco on what it accepts.
//
// A ParseError is the expected answer to bad input. Anything else is a bug and aborts: another
// exception, a crash or a sanitizer report, or a dataset that does not survive a rewrite
// (parse(format(d)) must equal d: boxes, indices, relations and their order, names, splits).
// Run with scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "vmrd/conversions/coco.hpp"
#include "vmrd/error.hpp"
#include "vmrd/types.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view input, const std::string& detail) {
  std::fprintf(stderr, "coco_fuzz: %s\n%s\n--- input (%zu bytes) ---\n%.*s\n--- end ---\n", what,
               detail.c_str(), input.size(), static_cast<int>(input.size()), input.data());
  std::abort();
}

// The first place where two datasets differ, in words.
std::string first_difference(const vmrd::Dataset& a, const vmrd::Dataset& b) {
  if (a.classes != b.classes) return "classes differ";
  if (a.has_class_file != b.has_class_file) return "has_class_file differs";
  if (a.ids != b.ids) return "ids differ";
  if (a.splits != b.splits) return "splits differ";
  if (a.annotations.size() != b.annotations.size()) return "the number of annotations differs";
  for (std::size_t k = 0; k < a.annotations.size(); ++k) {
    const vmrd::Annotation& x = a.annotations[k];
    const vmrd::Annotation& y = b.annotations[k];
    const std::string at = "annotation " + std::to_string(k) + ": ";
    if (x.objects.size() != y.objects.size()) return at + "the number of objects differs";
    for (std::size_t o = 0; o < x.objects.size(); ++o) {
      if (!(x.objects[o] == y.objects[o])) return at + "object " + std::to_string(o) + " differs";
    }
    if (!(x == y)) return at + "a field of the annotation differs";
  }
  return "operator== says they differ, but no field does";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  vmrd::Dataset first;
  vmrd::ConversionReport report;
  try {
    first = vmrd::parse_coco(input, "fuzz", report);
  } catch (const vmrd::ParseError&) {
    return 0;  // bad input, rejected as it should be
  } catch (const std::exception& e) {
    fail("parse_coco threw something other than ParseError", input, e.what());
  }

  std::string formatted;
  vmrd::Dataset second;
  try {
    vmrd::ConversionReport again;
    formatted = vmrd::format_coco(first, again);
    second = vmrd::parse_coco(formatted, "formatted", again);
  } catch (const std::exception& e) {
    fail("the formatted COCO does not parse", input, e.what());
  }
  if (!(second == first)) {
    fail("parse(format(d)) != d", input,
         first_difference(first, second) + "\n--- format(d) ---\n" + formatted);
  }
  return 0;
}
