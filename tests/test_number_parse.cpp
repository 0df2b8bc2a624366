// The one strict number rule (core/number_parse.hpp): the YAML 1.2 core
// schema's decimal grammar, the whole text, for every reader; parse_seed.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "core/number_parse.hpp"

namespace skyherd {
namespace {

TEST(NumberParse, SyntaxTable) {
  struct Case {
    const char* text;
    NumberSyntax want;
  };
  const Case cases[] = {
      {"0", NumberSyntax::Integer},     {"+3", NumberSyntax::Integer},   {"-14", NumberSyntax::Integer},
      {"007", NumberSyntax::Integer},   {"14.0", NumberSyntax::Real},    {"1e3", NumberSyntax::Real},
      {".5", NumberSyntax::Real},       {"5.", NumberSyntax::Real},      {"-6E-2", NumberSyntax::Real},
      {"+.5e+1", NumberSyntax::Real},   {".inf", NumberSyntax::NonFinite}, {"-.Inf", NumberSyntax::NonFinite},
      {".nan", NumberSyntax::NonFinite}, {"nan", NumberSyntax::NonFinite}, {"-Infinity", NumberSyntax::NonFinite},
      {"", NumberSyntax::None},         {"+-1", NumberSyntax::None},     {"--1", NumberSyntax::None},
      {"+", NumberSyntax::None},        {".", NumberSyntax::None},       {"1e", NumberSyntax::None},
      {"e3", NumberSyntax::None},       {"0x10", NumberSyntax::None},    {"1,5", NumberSyntax::None},
      {" 1", NumberSyntax::None},       {"1 ", NumberSyntax::None},      {"1.2.3", NumberSyntax::None},
      {"1_000", NumberSyntax::None},    {"-.nan", NumberSyntax::None},   {"0b1", NumberSyntax::None},
  };
  for (const Case& c : cases) EXPECT_EQ(number_syntax(c.text), c.want) << "'" << c.text << "'";
}

TEST(NumberParse, Values) {
  double x = 0;
  ASSERT_EQ(parse_real("-6e-2", &x), NumberStatus::Ok);
  EXPECT_EQ(x, -0.06);
  ASSERT_EQ(parse_real("+.5", &x), NumberStatus::Ok);
  EXPECT_EQ(x, 0.5);
  EXPECT_EQ(parse_real("1e999", &x), NumberStatus::OutOfRange);
  EXPECT_EQ(parse_real("-1e999", &x), NumberStatus::OutOfRange);
  EXPECT_EQ(parse_real("inf", &x), NumberStatus::NotFinite);
  EXPECT_EQ(parse_real("+-1", &x), NumberStatus::NotANumber);
  std::int64_t i = 0;
  ASSERT_EQ(parse_integer("-9223372036854775808", &i), NumberStatus::Ok);
  EXPECT_EQ(i, INT64_MIN);
  EXPECT_EQ(parse_integer("9223372036854775808", &i), NumberStatus::OutOfRange);
  EXPECT_EQ(parse_integer("14.0", &i), NumberStatus::NotANumber);
  std::uint64_t u = 0;
  ASSERT_EQ(parse_unsigned("+18446744073709551615", &u), NumberStatus::Ok);
  EXPECT_EQ(u, 18446744073709551615ULL);
  EXPECT_EQ(parse_unsigned("18446744073709551616", &u), NumberStatus::OutOfRange);
  EXPECT_EQ(parse_unsigned("-1", &u), NumberStatus::OutOfRange);
  EXPECT_EQ(parse_unsigned("-0", &u), NumberStatus::OutOfRange);
}

TEST(NumberParse, Seeds) {
  EXPECT_EQ(parse_seed("0"), 0u);
  EXPECT_EQ(parse_seed("18446744073709551615"), 18446744073709551615ULL);
  for (const char* bad : {"-1", "18446744073709551616", "0x10", "", "1.5", "1e3", " 1", "abc"}) {
    try {
      parse_seed(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--seed");
      EXPECT_EQ(e.allowed(), "an integer from 0 to 18446744073709551615");
    }
  }
  try {
    parse_seed("-1");
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(), "--seed: -1 is out of range (an integer from 0 to 18446744073709551615)");
  }
  try {
    parse_seed("", "seed");
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(), "seed: expected a seed, got nothing (an integer from 0 to 18446744073709551615)");
  }
}

}  // namespace
}  // namespace skyherd
