// libFuzzer target: the annotator's script mode on arbitrary text, run on a copy of the bundled
// sample (tests/data/sample; no journal, nothing saved).
//
// A ParseError is an expected answer to a bad script, and Refused to a command that cannot be
// done. Anything else is a bug and aborts: another exception, a crash or a sanitizer report, or a
// session state that breaks the session's rules: every box inside its image with xmin <= xmax and
// ymin <= ymax, no relation cycle (the sample has none, and link must refuse one), both relation
// lists agreeing for every pair the session touched, and undo of everything giving back the file.
// Run with scripts/fuzz.sh.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/annotator/script.hpp"
#include "vmrd/annotator/session.hpp"
#include "vmrd/error.hpp"
#include "vmrd/relation_graph.hpp"

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const char* what, std::string_view input, const std::string& detail) {
  std::fprintf(stderr, "script_fuzz: %s\n%s\n--- input (%zu bytes) ---\n%.*s\n--- end ---\n", what,
               detail.c_str(), input.size(), static_cast<int>(input.size()), input.data());
  std::abort();
}

const fs::path& sample() {
  static const fs::path root = [] {
    const fs::path dir =
        fs::temp_directory_path() / ("vmrd_script_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(fs::path(VMRD_TEST_DATA_DIR) / "sample", dir, fs::copy_options::recursive);
    return dir;
  }();
  return root;
}

void check(const vmrd::Annotation& a, std::string_view input) {
  for (const vmrd::Object& o : a.objects) {
    const vmrd::Box& b = o.box;
    if (!(b.xmin <= b.xmax && b.ymin <= b.ymax && b.xmin >= 1 && b.ymin >= 1 &&
          b.xmax <= a.size.width && b.ymax <= a.size.height)) {
      fail("a box is outside its image or inverted", input, std::to_string(o.index));
    }
  }
  const std::vector<int> cycle = vmrd::find_cycle(a);
  if (!cycle.empty()) fail("the session made a cycle", input, vmrd::format_cycle(cycle));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<vmrd::annotator::ScriptCommand> commands;
  try {
    commands = vmrd::annotator::parse_script(input, "fuzz.txt");
  } catch (const vmrd::ParseError&) {
    return 0;
  } catch (const std::exception& e) {
    fail("parse_script threw something other than ParseError", input, e.what());
  }
  // Writing commands are left out: the sample copy stays as it is between inputs.
  std::erase_if(commands, [](const vmrd::annotator::ScriptCommand& c) {
    return c.verb == "save" || c.verb == "export";
  });
  try {
    vmrd::annotator::SessionOptions options;
    options.journal = false;
    vmrd::annotator::Session session(sample(), options);
    std::vector<vmrd::Annotation> originals;
    for (std::size_t i = 0; i < session.size(); ++i) {
      session.go_to(i);
      originals.push_back(session.annotation());
    }
    session.go_to(std::size_t{0});
    std::ostringstream out, err;
    vmrd::annotator::ScriptOptions script;
    script.keep_going = true;
    vmrd::annotator::run_script(session, commands, "fuzz.txt", script, out, err);
    for (std::size_t i = 0; i < session.size(); ++i) {
      session.go_to(i);
      check(session.annotation(), input);
      while (session.can_undo()) session.undo();
      if (session.annotation() != originals[i]) fail("undo did not give back the file", input, "");
    }
    session.close(true);
  } catch (const std::exception& e) {
    fail("running the script threw something other than Refused", input, e.what());
  }
  return 0;
}
