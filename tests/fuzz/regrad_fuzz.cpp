// libFuzzer target: vmrd::parse_regrad_view on arbitrary bytes, split at the first NUL byte into
// info.json (before) and mrt.json (after; without a NUL, mrt.json is the documented example).
//
// A ParseError is the expected answer to bad input. Anything else is a bug and aborts: another
// exception, a crash or a sanitizer report, or a view that breaks the import's promises: every
// object's index unique, every relation named on both sides and only between objects of the
// view, boxes with xmin <= xmax and ymin <= ymax.
// Run with scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/conversions/regrad.hpp"
#include "vmrd/error.hpp"
#include "vmrd/types.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view input, const std::string& detail) {
  std::fprintf(stderr, "regrad_fuzz: %s\n%s\n--- input (%zu bytes) ---\n%.*s\n--- end ---\n", what,
               detail.c_str(), input.size(), static_cast<int>(input.size()), input.data());
  std::abort();
}

bool lists(const std::vector<int>& list, int index) {
  for (int v : list) {
    if (v == index) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view info = input.substr(0, nul);
  const std::string_view mrt =
      nul == std::string_view::npos
          ? std::string_view(
                R"({"table-1": ["birdhouse-2", "mug-4"], "birdhouse-2": [], "vessel-3": ["mug-4"], "mug-4": []})")
          : input.substr(nul + 1);
  vmrd::RegradView view;
  try {
    view = vmrd::parse_regrad_view(info, mrt, "info.json", "mrt.json");
  } catch (const vmrd::ParseError&) {
    return 0;  // bad input, rejected as it should be
  } catch (const std::exception& e) {
    fail("parse_regrad_view threw something other than ParseError", input, e.what());
  }
  const vmrd::Annotation& a = view.annotation;
  std::set<int> indices;
  for (const vmrd::Object& o : a.objects) {
    if (!indices.insert(o.index).second) fail("two objects share an index", input, o.name);
    if (!(o.box.xmin <= o.box.xmax && o.box.ymin <= o.box.ymax)) {
      fail("a box is inside out", input, o.name);
    }
  }
  for (const vmrd::Object& o : a.objects) {
    for (int p : o.parents) {
      const vmrd::Object* parent = a.find(p);
      if (!parent) fail("a parent is not an object of the view", input, o.name);
      if (!lists(parent->children, o.index)) fail("a relation is on one side only", input, o.name);
    }
    for (int c : o.children) {
      const vmrd::Object* child = a.find(c);
      if (!child) fail("a child is not an object of the view", input, o.name);
      if (!lists(child->parents, o.index)) fail("a relation is on one side only", input, o.name);
    }
  }
  return 0;
}
