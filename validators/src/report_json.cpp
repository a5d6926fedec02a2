// `vmrd validate --json`: the report as one JSON object, written with vmrd/json_text.hpp (the
// validators depend on vmrd::core only, not on a JSON library).
#include <string>
#include <vector>

#include "vmrd/json_text.hpp"
#include "vmrd/validators/validate.hpp"

namespace vmrd::validators {

namespace {

// A number as JSON, or null where there is none.
std::string number_or_null(const std::optional<int>& v) {
  return v ? std::to_string(*v) : "null";
}

// One finding as a JSON object: code, severity, file, line, column, object, message.
std::string finding_json(const Finding& f) {
  JsonObject j;
  j.set("code", json_string(f.code));
  j.set("severity", json_string(to_string(f.severity)));
  j.set("file", json_string(f.file));
  j.set("line", number_or_null(f.line));
  j.set("column", f.line ? number_or_null(f.column) : "null");
  j.set("object", number_or_null(f.object));
  j.set("message", json_string(f.message));
  return j.text();
}

// What was left out of one code in one file, as a JSON object: code, severity, file, count.
std::string suppressed_json(const SuppressedFindings& s) {
  JsonObject j;
  j.set("code", json_string(s.code));
  j.set("severity", json_string(to_string(s.severity)));
  j.set("file", json_string(s.file));
  j.set("count", std::to_string(s.count));
  return j.text();
}

// The totals, every finding counted: annotations, errors, warnings and the findings of each code.
std::string summary_json(const ValidationReport& report) {
  JsonObject by_code;
  for (const auto& [code, count] : report.by_code()) by_code.set(code, std::to_string(count));
  JsonObject j;
  j.set("annotations", std::to_string(report.annotations));
  j.set("errors", std::to_string(report.errors()));
  j.set("warnings", std::to_string(report.warnings()));
  j.set("by_code", by_code.text());
  return j.text();
}

}  // namespace

std::string format_report_json(const ValidationReport& report) {
  std::vector<std::string> findings, suppressed;
  findings.reserve(report.findings.size());
  for (const Finding& f : report.findings) findings.push_back(finding_json(f));
  for (const SuppressedFindings& s : report.suppressed) suppressed.push_back(suppressed_json(s));
  JsonObject j;
  j.set("findings", json_array(findings));
  j.set("suppressed", json_array(suppressed));
  j.set("summary", summary_json(report));
  return j.text();
}

}  // namespace vmrd::validators
