#include "cli_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vmrd::cli {

namespace {

// %g: 0.05 as 0.05, 4 as 4.
std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// `text` as a T, all of it (from_chars: no leading spaces or +, nothing after the number).
template <typename T>
std::optional<T> parse_entire(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> parse_number(const std::string& text) {
  const std::optional<double> value = parse_entire<double>(text);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_whole_number(const std::string& text) {
  return parse_entire<long long>(text);
}

std::optional<std::uint64_t> parse_unsigned_whole_number(const std::string& text) {
  return parse_entire<std::uint64_t>(text);
}

CLI::Validator number_in(double lo, double hi) {
  const std::string range = "[" + shown(lo) + ", " + shown(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        const std::optional<double> x = parse_number(v);
        if (x && *x >= lo && *x <= hi) return "";
        return "a number in " + range + ", not '" + v + "'";
      },
      "NUMBER in " + range);
}

CLI::Validator number_between(double lo, double hi) {
  const std::string range = "(" + shown(lo) + ", " + shown(hi) + ")";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        const std::optional<double> x = parse_number(v);
        if (x && *x > lo && *x < hi) return "";
        return "a number in " + range + ", not '" + v + "'";
      },
      "NUMBER in " + range);
}

CLI::Validator number_at_least_below(double lo, double hi) {
  const std::string range = "[" + shown(lo) + ", " + shown(hi) + ")";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        const std::optional<double> x = parse_number(v);
        if (x && *x >= lo && *x < hi) return "";
        return "a number in " + range + ", not '" + v + "'";
      },
      "NUMBER in " + range);
}

CLI::Validator number_above_at_most(double lo, double hi) {
  const std::string range = "(" + shown(lo) + ", " + shown(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        const std::optional<double> x = parse_number(v);
        if (x && *x > lo && *x <= hi) return "";
        return "a number in " + range + ", not '" + v + "'";
      },
      "NUMBER in " + range);
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const std::optional<double> x = parse_number(v);
        if (x && *x > 0) return "";
        return "a positive number, not '" + v + "'";
      },
      "NUMBER > 0");
}

CLI::Validator whole_number_in(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) -> std::string {
        const std::optional<long long> n = parse_whole_number(v);
        if (n && *n >= lo && *n <= hi) return "";
        return "a whole number in " + range + ", not '" + v + "'";
      },
      "INTEGER in " + range);
}

CLI::Validator whole_number_at_least(long long lo) {
  const std::string least = std::to_string(lo);
  return CLI::Validator(
      [lo, least](std::string& v) -> std::string {
        const std::optional<long long> n = parse_whole_number(v);
        if (n && *n >= lo) return "";
        return "a whole number of at least " + least + ", not '" + v + "'";
      },
      "INTEGER >= " + least);
}

CLI::Validator seed_number() {
  const std::string range =
      "[0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
  return CLI::Validator(
      [range](std::string& v) -> std::string {
        if (parse_unsigned_whole_number(v)) return "";
        return "a whole number in " + range + ", not '" + v + "'";
      },
      "INTEGER in " + range);
}

}  // namespace vmrd::cli
