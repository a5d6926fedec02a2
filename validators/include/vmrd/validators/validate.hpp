// `vmrd validate`: every check of docs/validation.md over a dataset folder.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/image_header.hpp"
#include "vmrd/types.hpp"
#include "vmrd/validators/finding.hpp"

namespace vmrd::validators {

// What the checks of one annotation need to know besides the file itself.
struct AnnotationContext {
  std::string id;
  std::string file;                         // as reported, e.g. "Annotations/00042.xml"
  const std::vector<std::string>* classes;  // the class list (required)
  std::optional<ImageHeader> image;         // the real image's header, when read
  // Grasps: whether the dataset has grasp files, and this image's file text if it has one.
  bool dataset_has_grasps = false;
  std::optional<std::string> grasp_text;
  std::string grasp_file;        // e.g. "Grasps/00042.txt"
  std::string grasp_unreadable;  // why the grasp file, which is there, cannot be read (or empty)
};

// Every finding about one annotation (its XML text), its grasps and its image's size: the
// annotation's, then the grasp file's, each file's by line and column (sort_in_file_order), every
// one (validate_dataset caps them: ValidateOptions::max_per_code).
// Never throws on bad input.
std::vector<Finding> validate_annotation_text(std::string_view xml, const AnnotationContext& ctx);

struct ValidateOptions {
  std::string split;                 // empty: every annotation
  std::vector<std::string> classes;  // empty: classes.txt, or the 31 VMRD classes
  bool check_images = true;          // read image headers (missing, unreadable, size)
  unsigned threads = 0;              // 0: one per core
  // At most this many findings of one code in one file are kept in the report, the first in
  // report order; the others are counted in ValidationReport::suppressed. 0: keep every one.
  std::size_t max_per_code = 20;
  std::function<void(std::size_t done, std::size_t total)> progress;  // on the calling thread
};

// The findings of one code in one file left out by ValidateOptions::max_per_code.
struct SuppressedFindings {
  std::string code;
  Severity severity = Severity::error;
  std::string file;
  std::size_t count = 0;  // findings left out (every one of them counted in the report's totals)
  // The position in ValidationReport::findings of the last finding of this code and file that
  // was kept: the text output says "... and N more" right after it.
  std::size_t after = 0;
  bool operator==(const SuppressedFindings&) const = default;
};

struct ValidationReport {
  // Dataset-level findings first (classes.txt, then the split lists by name), then per id in id
  // order (its annotation's, its image's, its grasps'); each file's in file order.
  std::vector<Finding> findings;
  // What max_per_code left out, per file and code, in the order of `after`.
  std::vector<SuppressedFindings> suppressed;
  std::size_t annotations = 0;  // annotations checked
  // Every finding, those left out included.
  std::size_t errors() const;
  std::size_t warnings() const;
  std::map<std::string, std::size_t> by_code() const;
};

// `Annotations/00001.xml: warning: [relation-one-sided] ... and 99979 more`
std::string format_suppressed(const SuppressedFindings& suppressed);

// What `vmrd validate --json` prints (without the final line break): {"findings": [...],
// "suppressed": [...], "summary": {...}}, each finding with code, severity, file, line, column
// (null without a line), object and message (null where none applies); each suppressed entry
// with code, severity, file and count; the summary with annotations, errors, warnings and
// by_code, every finding counted. Laid out as vmrd/json_text.hpp writes JSON.
std::string format_report_json(const ValidationReport& report);

// Throws vmrd::ParseError when ROOT is not a dataset (no Annotations folder) or the split named
// does not exist; everything else is a finding.
ValidationReport validate_dataset(const std::filesystem::path& root,
                                  const ValidateOptions& options = {});

}  // namespace vmrd::validators
