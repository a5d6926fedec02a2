#include <gtest/gtest.h>

#include "vmrd/validators/validate.hpp"

namespace vmrd::validators {
namespace {

TEST(ReportJson, ExactText) {
  ValidationReport report;
  report.annotations = 2;
  Finding a;
  a.code = "box-inverted";
  a.severity = Severity::error;
  a.file = "Annotations/0\xFF.xml";
  a.line = 7;
  a.column = 3;
  a.object = 2;
  a.message = "xmin \"5\" > xmax";
  Finding b;
  b.code = "not-in-split";
  b.severity = Severity::warning;
  b.file = "Annotations/00002.xml";
  b.column = 4;  // without a line, no column either
  b.message = "annotation '00002' is in no split";
  report.findings = {a, b};
  SuppressedFindings s;
  s.code = "box-inverted";
  s.severity = Severity::error;
  s.file = "Annotations/0\xFF.xml";
  s.count = 5;
  report.suppressed = {s};
  EXPECT_EQ(format_report_json(report),
            "{\n"
            "  \"findings\": [\n"
            "    {\n"
            "      \"code\": \"box-inverted\",\n"
            "      \"severity\": \"error\",\n"
            "      \"file\": \"Annotations/0\\\\xFF.xml\",\n"
            "      \"line\": 7,\n"
            "      \"column\": 3,\n"
            "      \"object\": 2,\n"
            "      \"message\": \"xmin \\\"5\\\" > xmax\"\n"
            "    },\n"
            "    {\n"
            "      \"code\": \"not-in-split\",\n"
            "      \"severity\": \"warning\",\n"
            "      \"file\": \"Annotations/00002.xml\",\n"
            "      \"line\": null,\n"
            "      \"column\": null,\n"
            "      \"object\": null,\n"
            "      \"message\": \"annotation '00002' is in no split\"\n"
            "    }\n"
            "  ],\n"
            "  \"suppressed\": [\n"
            "    {\n"
            "      \"code\": \"box-inverted\",\n"
            "      \"severity\": \"error\",\n"
            "      \"file\": \"Annotations/0\\\\xFF.xml\",\n"
            "      \"count\": 5\n"
            "    }\n"
            "  ],\n"
            "  \"summary\": {\n"
            "    \"annotations\": 2,\n"
            "    \"errors\": 6,\n"
            "    \"warnings\": 1,\n"
            "    \"by_code\": {\n"
            "      \"box-inverted\": 6,\n"
            "      \"not-in-split\": 1\n"
            "    }\n"
            "  }\n"
            "}");
}

TEST(ReportJson, NoFindings) {
  ValidationReport report;
  report.annotations = 1;
  EXPECT_EQ(format_report_json(report),
            "{\n  \"findings\": [],\n  \"suppressed\": [],\n  \"summary\": {\n"
            "    \"annotations\": 1,\n    \"errors\": 0,\n    \"warnings\": 0,\n"
            "    \"by_code\": {}\n  }\n}");
}

}  // namespace
}  // namespace vmrd::validators
