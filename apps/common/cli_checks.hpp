// Checks of the vmrd and vmrn commands' number options. A refusal names what the option takes
// and the value given ("vmrn train: --lr: a positive number, not '0'"), where CLI11's own range
// checks print their bounds in full ("Value 0 not in range 0.000000 to 1797693...", 308 digits).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace vmrd::cli {

// `text`, whole, as a finite number (`1e-3`, `.5`) or a whole number (`12`, `-3`); nothing for
// anything else: a sign of +, spaces, trailing characters, inf, nan, or a whole number past
// the range of long long.
std::optional<double> parse_number(const std::string& text);
std::optional<long long> parse_whole_number(const std::string& text);
// `text`, whole, as a whole number in [0, 2^64 - 1]: no sign at all (`-1` is refused, not
// wrapped to 18446744073709551615).
std::optional<std::uint64_t> parse_unsigned_whole_number(const std::string& text);

// A number in [lo, hi]: "a number in [0, 1], not '1.5'". Help: "NUMBER in [0, 1]".
CLI::Validator number_in(double lo, double hi);
// A number strictly between lo and hi: "a number in (0, 1), not '1'". Help: "NUMBER in (0, 1)".
CLI::Validator number_between(double lo, double hi);
// A number in [lo, hi): "a number in [0, 1), not '1'". Help: "NUMBER in [0, 1)".
CLI::Validator number_at_least_below(double lo, double hi);
// A number in (lo, hi]: "a number in (0, 1], not '0'". Help: "NUMBER in (0, 1]".
CLI::Validator number_above_at_most(double lo, double hi);
// A number above 0: "a positive number, not '0'". Help: "NUMBER > 0".
CLI::Validator positive_number();
// A whole number in [lo, hi]: "a whole number in [0, 16], not '17'". Help: "INTEGER in [0, 16]".
CLI::Validator whole_number_in(long long lo, long long hi);
// A whole number of at least lo: "a whole number of at least 1, not '0'". Help: "INTEGER >= 1".
CLI::Validator whole_number_at_least(long long lo);
// A seed: a whole number in [0, 2^64 - 1]: "a whole number in [0, 18446744073709551615], not
// '-1'". Help: "INTEGER in [0, 18446744073709551615]".
CLI::Validator seed_number();

}  // namespace vmrd::cli
