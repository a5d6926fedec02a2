// The commands' number checks (apps/common/cli_checks.hpp): what they accept, and the exact
// refusal and help text. tests/apps/vmrd_cli_test.cpp and vmrn_cli_test.cpp check that the
// commands use them.
#include <gtest/gtest.h>

#include <string>

#include "cli_checks.hpp"

namespace vmrd::cli {
namespace {

// What a check says of `value`: "" when it takes it.
std::string verdict(const CLI::Validator& check, std::string value) {
  return check(value);
}

TEST(Checks, ParseNumberTakesWholeFiniteNumbersOnly) {
  EXPECT_EQ(parse_number("1e-3"), 0.001);
  EXPECT_EQ(parse_number(".5"), 0.5);
  EXPECT_EQ(parse_number("-0.25"), -0.25);
  EXPECT_EQ(parse_number("12"), 12.0);
  for (const std::string bad :
       {"", " 1", "1 ", "+1", "1x", "0.5.1", "inf", "-inf", "nan", "1e400", "0x10", "one"})
    EXPECT_EQ(parse_number(bad), std::nullopt) << "'" << bad << "'";
}

TEST(Checks, ParseWholeNumberTakesIntegersOnly) {
  EXPECT_EQ(parse_whole_number("12"), 12);
  EXPECT_EQ(parse_whole_number("-3"), -3);
  EXPECT_EQ(parse_whole_number("0"), 0);
  EXPECT_EQ(parse_whole_number("9223372036854775807"), 9223372036854775807LL);
  for (const std::string bad :
       {"", "1.5", "1e3", "+1", " 1", "1 ", "0x10", "9223372036854775808", "ten"})
    EXPECT_EQ(parse_whole_number(bad), std::nullopt) << "'" << bad << "'";
}

TEST(Checks, NumberIn) {
  const CLI::Validator check = number_in(0, 1);
  for (const std::string good : {"0", "1", "0.5", "1e-3", "-0"})
    EXPECT_EQ(verdict(check, good), "") << good;
  EXPECT_EQ(verdict(check, "1.5"), "a number in [0, 1], not '1.5'");
  EXPECT_EQ(verdict(check, "-0.1"), "a number in [0, 1], not '-0.1'");
  EXPECT_EQ(verdict(check, "nan"), "a number in [0, 1], not 'nan'");
  EXPECT_EQ(verdict(check, "half"), "a number in [0, 1], not 'half'");
  EXPECT_EQ(check.get_description(), "NUMBER in [0, 1]");
  const CLI::Validator zoom = number_in(1, 4);
  EXPECT_EQ(verdict(zoom, "4"), "");
  EXPECT_EQ(verdict(zoom, "4.5"), "a number in [1, 4], not '4.5'");
  EXPECT_EQ(number_in(0.05, 2.5).get_description(), "NUMBER in [0.05, 2.5]");
}

TEST(Checks, HalfOpenRanges) {
  const CLI::Validator ema = number_at_least_below(0, 1);
  for (const std::string good : {"0", "0.5", "0.999"}) EXPECT_EQ(verdict(ema, good), "") << good;
  EXPECT_EQ(verdict(ema, "1"), "a number in [0, 1), not '1'");
  EXPECT_EQ(verdict(ema, "-0.1"), "a number in [0, 1), not '-0.1'");
  EXPECT_EQ(ema.get_description(), "NUMBER in [0, 1)");
  const CLI::Validator iou = number_above_at_most(0, 1);
  for (const std::string good : {"1", "0.5", "1e-3"}) EXPECT_EQ(verdict(iou, good), "") << good;
  EXPECT_EQ(verdict(iou, "0"), "a number in (0, 1], not '0'");
  EXPECT_EQ(verdict(iou, "nan"), "a number in (0, 1], not 'nan'");
  EXPECT_EQ(iou.get_description(), "NUMBER in (0, 1]");
}

TEST(Checks, PositiveNumber) {
  const CLI::Validator check = positive_number();
  for (const std::string good : {"1", "0.001", "1e-9", "90"})
    EXPECT_EQ(verdict(check, good), "") << good;
  for (const std::string bad : {"0", "-1", "inf", "nan", "", "5min"})
    EXPECT_EQ(verdict(check, bad), "a positive number, not '" + bad + "'");
  EXPECT_EQ(check.get_description(), "NUMBER > 0");
}

TEST(Checks, WholeNumberIn) {
  const CLI::Validator check = whole_number_in(0, 16);
  for (const std::string good : {"0", "7", "16"}) EXPECT_EQ(verdict(check, good), "") << good;
  for (const std::string bad : {"17", "-1", "2.5", "two"})
    EXPECT_EQ(verdict(check, bad), "a whole number in [0, 16], not '" + bad + "'");
  EXPECT_EQ(check.get_description(), "INTEGER in [0, 16]");
}

TEST(Checks, WholeNumberAtLeast) {
  const CLI::Validator one = whole_number_at_least(1);
  for (const std::string good : {"1", "8", "100000"}) EXPECT_EQ(verdict(one, good), "") << good;
  for (const std::string bad : {"0", "-2", "1.5", "1e3", ""})
    EXPECT_EQ(verdict(one, bad), "a whole number of at least 1, not '" + bad + "'");
  EXPECT_EQ(one.get_description(), "INTEGER >= 1");
  const CLI::Validator zero = whole_number_at_least(0);
  EXPECT_EQ(verdict(zero, "0"), "");
  EXPECT_EQ(verdict(zero, "-1"), "a whole number of at least 0, not '-1'");
  EXPECT_EQ(zero.get_description(), "INTEGER >= 0");
}

TEST(Checks, ParseUnsignedWholeNumberTakesNoSign) {
  EXPECT_EQ(parse_unsigned_whole_number("0"), 0u);
  EXPECT_EQ(parse_unsigned_whole_number("18446744073709551615"), 18446744073709551615ULL);
  for (const std::string bad :
       {"", "-1", "-0", "+1", " 1", "1 ", "1.5", "1e3", "0x10", "18446744073709551616", "ten"})
    EXPECT_EQ(parse_unsigned_whole_number(bad), std::nullopt) << "'" << bad << "'";
}

TEST(Checks, NumberBetween) {
  const CLI::Validator check = number_between(0, 1);
  for (const std::string good : {"0.5", "1e-9", "0.999999"})
    EXPECT_EQ(verdict(check, good), "") << good;
  for (const std::string bad : {"0", "-0", "1", "1.5", "-0.1", "nan", "inf", "", "half"})
    EXPECT_EQ(verdict(check, bad), "a number in (0, 1), not '" + bad + "'");
  EXPECT_EQ(check.get_description(), "NUMBER in (0, 1)");
}

TEST(Checks, SeedNumber) {
  const CLI::Validator check = seed_number();
  for (const std::string good : {"0", "42", "18446744073709551615"})
    EXPECT_EQ(verdict(check, good), "") << good;
  for (const std::string bad :
       {"-1", "-18446744073709551615", "18446744073709551616", "1.5", "1e3", "+7", "", "seven"})
    EXPECT_EQ(verdict(check, bad),
              "a whole number in [0, 18446744073709551615], not '" + bad + "'");
  EXPECT_EQ(check.get_description(), "INTEGER in [0, 18446744073709551615]");
}

}  // namespace
}  // namespace vmrd::cli
