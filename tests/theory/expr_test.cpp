// Tests of the exact parser for printed thesis expressions (theory/exact/expr.hpp).
//
// Expected values are derived by hand in the comments (never copied from the thesis) and compared
// exactly; where an expression is checked by value instead, the independent oracle is IEEE double
// arithmetic on the same expression, with the tolerance stated.
#include "theory/exact/expr.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainproof::exact {
namespace {

const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();

ExactValue value(const Q23& c) { return ExactValue{c, 0}; }
ExactValue pi_times(const Q23& c) { return ExactValue{c, 1}; }
Q23 q(long num, long den = 1) { return Q23::rational(num, den); }

ExactValue parse(const std::string& text) { return parse_exact_expression(text); }

// ---------------------------------------------------------------------------------------------------
// Exact values

TEST(ExactExpression, ThesisStyleRadicals) {
  // 1/(2 sqrt3) = sqrt3/6 (multiply by sqrt3/sqrt3)
  EXPECT_EQ(parse("1/(2*sqrt(3))"), value(s3 / Q23(6)));
  // sqrt3 sqrt6 = sqrt18 = 3 sqrt2, so 3 sqrt2/72 = sqrt2/24
  EXPECT_EQ(parse("sqrt(3)*sqrt(6)/72"), value(s2 / Q23(24)));
  // pi/(3 sqrt2) = pi sqrt2/6
  EXPECT_EQ(parse("pi/(3*sqrt(2))"), pi_times(s2 / Q23(6)));
  EXPECT_EQ(parse("pi/(3*sqrt(2))").str(), "pi*sqrt(2)/6");
  EXPECT_EQ(parse("0.5*sqrt(3)"), value(s3 / Q23(2)));
  // -1/(4 sqrt3) sqrt(2/3) = -sqrt(2/3)/(4 sqrt3) = -sqrt2/(4*3) = -sqrt2/12
  EXPECT_EQ(parse("-1/(4*sqrt(3))*sqrt(2/3)"), value(-s2 / Q23(12)));
  EXPECT_EQ(parse("sqrt(2/3)"), value(s6 / Q23(3)));  // sqrt(6/9)
  EXPECT_EQ(parse("sqrt(3/8)"), value(s6 / Q23(4)));  // sqrt(6/16)
  EXPECT_EQ(parse("sqrt(18)"), value(Q23(3) * s2));
  EXPECT_EQ(parse("sqrt(8/3)"), value(Q23(2) * s6 / Q23(3)));  // sqrt(24/9) = 2 sqrt6/3
  EXPECT_EQ(parse("sqrt(5 + 2*sqrt(6))"), value(s2 + s3));     // (sqrt2 + sqrt3)^2 = 5 + 2 sqrt6
  EXPECT_EQ(parse("sqrt(2 - sqrt(3))"), value((s6 - s2) / Q23(2)));
  EXPECT_EQ(parse("1/2 - sqrt(3)/6"), value(q(1, 2) - s3 / Q23(6)));
  EXPECT_EQ(parse("(1/2)*(1/sqrt(3))"), value(s3 / Q23(6)));
  // 2 sqrt(2/3) = 2 sqrt6/3: the HCP layer spacing doubled (c of the lattice)
  EXPECT_EQ(parse("2*sqrt(2/3)"), value(Q23(2) * s6 / Q23(3)));
}

TEST(ExactExpression, DecimalsAreExactRationals) {
  EXPECT_EQ(parse("0.35355"), value(q(7071, 20000)));    // 35355/100000, gcd 5
  EXPECT_EQ(parse("6.32e-7"), value(q(79, 125000000)));  // 632/10^9, gcd 8
  EXPECT_EQ(parse("1.153e-9"), value(Q23(mpq_class(mpz_class(1153), mpz_class("1000000000000", 10)))));
  EXPECT_EQ(parse("1E3"), value(q(1000)));
  EXPECT_EQ(parse("2.5E+2"), value(q(250)));
  EXPECT_EQ(parse(".5"), value(q(1, 2)));
  EXPECT_EQ(parse("5."), value(q(5)));
  EXPECT_EQ(parse("007"), value(q(7)));                           // decimal, not octal
  EXPECT_EQ(parse("0.035355"), value(q(7071, 200000)));           // leading zeros after the point
  EXPECT_EQ(parse("-0.06804"), value(q(-1701, 25000)));           // 6804/100000, gcd 4
  EXPECT_EQ(parse("1.07e-3"), value(q(107, 100000)));             // the thesis radius in m
  EXPECT_EQ(parse("2*1.07e-3 - 1e-6"), value(q(2139, 1000000)));  // branch length 2a - delta
  EXPECT_EQ(parse("0e5"), value(Q23()));
  // a long literal is still exact: 0.1 repeated is not 1/9
  EXPECT_NE(parse("0.1111111111111111111111111111111111111"), value(q(1, 9)));
}

TEST(ExactExpression, OperatorsPrecedenceAndPowers) {
  EXPECT_EQ(parse("1 + 2*3"), value(q(7)));
  EXPECT_EQ(parse("(1 + 2)*3"), value(q(9)));
  EXPECT_EQ(parse("8/4/2"), value(q(1)));  // left associative
  EXPECT_EQ(parse("8 - 4 - 2"), value(q(2)));
  EXPECT_EQ(parse("2^10"), value(q(1024)));
  EXPECT_EQ(parse("2**10"), value(q(1024)));
  EXPECT_EQ(parse("2**-2"), value(q(1, 4)));
  EXPECT_EQ(parse("-2**2"), value(q(-4)));  // Python/SymPy: power binds tighter than unary minus
  EXPECT_EQ(parse("(-2)**2"), value(q(4)));
  EXPECT_EQ(parse("2**3**2"), value(q(512)));  // right associative: 2**9
  EXPECT_EQ(parse("--3"), value(q(3)));
  EXPECT_EQ(parse("+3 - -3"), value(q(6)));
  EXPECT_EQ(parse("sqrt(2)**3"), value(Q23(2) * s2));
  EXPECT_EQ(parse("(1 + sqrt(2))**-1"), value(s2 - Q23(1)));  // (sqrt2 + 1)(sqrt2 - 1) = 1
  EXPECT_EQ(parse("(sqrt(3) - sqrt(2))**2"), value(Q23(5) - Q23(2) * s6));
  EXPECT_EQ(parse("8**(1/2)"), value(Q23(2) * s2));
  EXPECT_EQ(parse("(2/3)**(3/2)"), value(Q23(2) * s6 / Q23(9)));  // (sqrt6/3)^3 = 6 sqrt6/27
  EXPECT_EQ(parse("(2/3)**(-1/2)"), value(s6 / Q23(2)));          // 1/(sqrt6/3) = 3/sqrt6 = sqrt6/2
  EXPECT_EQ(parse("0**0"), value(q(1)));                          // SymPy's convention
  EXPECT_EQ(parse("0**3"), value(Q23()));
  EXPECT_EQ(parse("  1 /  ( 2 * sqrt ( 3 ) )  "), value(s3 / Q23(6)));
}

TEST(ExactExpression, PiStaysSymbolic) {
  EXPECT_EQ(parse("pi"), pi_times(Q23(1)));
  // sphere volume 4/3 pi a^3 at a = 1/2: pi/6
  EXPECT_EQ(parse("4*pi/3*(1/2)**3"), pi_times(q(1, 6)));
  EXPECT_EQ(parse("pi*(1/2 + sqrt(3)/6)"), pi_times(q(1, 2) + s3 / Q23(6)));
  EXPECT_EQ(parse("pi/2 + pi/3"), pi_times(q(5, 6)));
  EXPECT_EQ(parse("pi**2/pi"), pi_times(Q23(1)));  // intermediate pi^2 is fine
  EXPECT_EQ(parse("pi/pi"), value(Q23(1)));
  EXPECT_EQ(parse("sqrt(pi**2)"), pi_times(Q23(1)));
  EXPECT_EQ(parse("(pi**2)**(1/2)"), pi_times(Q23(1)));
  EXPECT_EQ(parse("pi - pi + 1"), value(Q23(1)));  // zero carries no power of pi
  EXPECT_EQ(parse("0*pi + 1"), value(Q23(1)));
  EXPECT_EQ(parse("1 + 0*pi"), value(Q23(1)));
  EXPECT_EQ(parse("pi - pi"), value(Q23()));
  EXPECT_EQ(parse("3*sqrt(2)*pi/8").str(), "3*pi*sqrt(2)/8");
  EXPECT_TRUE(parse("pi/6").has_pi());
  EXPECT_FALSE(parse("pi/pi").has_pi());
}

// Q23::str() and PiTimes::str() print SymPy syntax, so their output reads back exactly.
TEST(ExactExpression, ReadsBackCanonicalForms) {
  std::mt19937_64 g(20060602);  // fixed seed
  std::uniform_int_distribution<int> coin(0, 3), num(-9999, 9999), den(1, 9999);
  auto rational = [&] {
    if (coin(g) == 0) return mpq_class(0);
    mpq_class r(num(g), den(g));
    r.canonicalize();
    return r;
  };
  for (int i = 0; i < 300; ++i) {
    const Q23 x(rational(), rational(), rational(), rational());
    EXPECT_EQ(parse(x.str()), value(x)) << x.str();
    EXPECT_EQ(parse(PiTimes{x}.str()), x.is_zero() ? value(Q23()) : pi_times(x)) << PiTimes{x}.str();
    EXPECT_EQ(parse(x.str()).str(), x.str());
  }
}

// By value, against IEEE double arithmetic of the same expression: each double operation rounds with
// relative error <= 2^-53 and these expressions have no cancellation, so 16 ulps is a wide bound.
TEST(ExactExpression, AgreesWithDoubleArithmetic) {
  const double pi = std::numbers::pi;
  const struct {
    const char* text;
    double expected;
  } cases[] = {
      {"sqrt(3)/(4*sqrt(2)) + 1/8", std::sqrt(3.0) / (4 * std::sqrt(2.0)) + 1.0 / 8},
      {"2*pi*sqrt(2)/3", 2 * pi * std::sqrt(2.0) / 3},
      {"pi/(3*sqrt(2))", pi / (3 * std::sqrt(2.0))},
      {"(1 + sqrt(2))**5", std::pow(1 + std::sqrt(2.0), 5)},
      {"sqrt(6)/9 * 1e5 / 2.139e-3", std::sqrt(6.0) / 9 * 1e5 / 2.139e-3},
      {"3**-4 + sqrt(2/3)", std::pow(3.0, -4) + std::sqrt(2.0 / 3)},
  };
  for (const auto& c : cases) {
    const double got = parse(c.text).to_double();
    EXPECT_NEAR(got, c.expected, 16 * std::abs(c.expected) * 0x1p-53) << c.text;
  }
  EXPECT_EQ(parse("sqrt(2)").to_double(), std::sqrt(2.0));  // correctly rounded, as IEEE sqrt is
  EXPECT_EQ(parse("sqrt(2)").decimal(5), "1.4142");
  EXPECT_EQ(parse("pi").decimal(6), PiTimes{Q23(1)}.decimal(6));
  std::ostringstream os;
  os << parse("pi/6");
  EXPECT_EQ(os.str(), "pi/6");
}

// ---------------------------------------------------------------------------------------------------
// Errors

// The message names the expression, the 0-based position and what was expected.
void expect_error(const std::string& text, std::size_t position, const std::string& expected) {
  try {
    const ExactValue v = parse(text);
    ADD_FAILURE() << "no exception for \"" << text << "\", got " << v;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("\"" + text + "\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("at position " + std::to_string(position) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected " + expected), std::string::npos) << msg;
  }
}

TEST(ExactExpressionErrors, NameExpressionPositionAndExpectation) {
  expect_error("sqrt(5)", 0, "an argument of sqrt whose root lies in Q(sqrt2, sqrt3)");
  expect_error("1 + sqrt(5)", 4, "an argument of sqrt whose root lies in Q(sqrt2, sqrt3)");
  expect_error("sqrt(1 + sqrt(2))", 0, "an argument of sqrt whose root lies");  // 1 - sqrt2 < 0: no root
  expect_error("1/0", 1, "a nonzero divisor");
  expect_error("1/(sqrt(2) - sqrt(2))", 1, "a nonzero divisor");
  expect_error("2*", 2, "a number, 'pi', 'sqrt(' or '('");
  expect_error("(1", 2, "')' to close the '(' at position 0");
  expect_error("pi + 1", 3, "terms of the same power of pi");
  expect_error("1 - pi", 2, "terms of the same power of pi");
  expect_error("", 0, "an expression");
  expect_error("   ", 3, "an expression");
  expect_error("2 3", 2, "an operator");
  expect_error("2pi", 1, "an operator");
  expect_error(")", 0, "a number, 'pi', 'sqrt(' or '('");
  expect_error("abc", 0, "a number, 'pi', 'sqrt(' or '(' (unknown name 'abc')");
  expect_error("E", 0, "a number, 'pi', 'sqrt(' or '(' (unknown name 'E')");
  expect_error("sqrt 2", 5, "'(' after sqrt");
  expect_error("sqrt(2", 6, "')' to close sqrt( at position 0");
  expect_error("sqrt(-2)", 0, "a non-negative argument of sqrt");
  expect_error("sqrt(pi)", 0, "an argument of sqrt without an odd power of pi");
  expect_error("pi**2", 0, "a value c or c*pi");
  expect_error("1/pi", 0, "a value c or c*pi");
  expect_error("2**(1/3)", 3, "an integer or half-integer exponent");
  expect_error("2**pi", 3, "an integer or half-integer exponent");
  expect_error("2**sqrt(2)", 3, "an integer or half-integer exponent");
  expect_error("0**-1", 1, "a nonzero base under a negative exponent");
  expect_error("(-2)**(1/2)", 4, "a base whose square root lies in Q(sqrt2, sqrt3)");
  expect_error("pi**(1/2)", 2, "a base without an odd power of pi");
  expect_error("2**100000", 3, "an exponent of magnitude at most 10000");
  expect_error("1e100000", 0, "a decimal exponent of magnitude at most 10000");
  expect_error("(pi**100)**101", 9, "a power of pi of magnitude at most 10000");
  expect_error("((1+sqrt(2))**10000)**10000", 20, "a power whose exact value has at most about");
  expect_error("1e", 2, "the digits of the exponent");
  expect_error("1e-", 3, "the digits of the exponent");
  expect_error(".", 0, "a number, 'pi', 'sqrt(' or '('");
  expect_error("1.2.3", 3, "an operator");
  expect_error("2 ** ", 5, "a number, 'pi', 'sqrt(' or '('");
}

// ---------------------------------------------------------------------------------------------------
// Printed decimals

TEST(PrintedDecimal, IsDecimalLiteral) {
  for (const char* yes : {"-0.06804", "1.153e-9", "12", "+.5E+3", "5.", "0", "0.000", "1e5", "2139"})
    EXPECT_TRUE(is_decimal_literal(yes)) << yes;
  for (const char* no : {"1/2", "1e", " 1", "1 ", ".", "", "-", "+", "1.2.3", "e5", "1e+", "0x10", "1,5", "pi", "--1", "1e5.0", "sqrt(2)"})
    EXPECT_FALSE(is_decimal_literal(no)) << no;
}

TEST(PrintedDecimal, SignificantDigits) {
  EXPECT_EQ(printed_significant_digits("-0.06804"), 4);
  EXPECT_EQ(printed_significant_digits("1.153e-9"), 4);
  EXPECT_EQ(printed_significant_digits("0.0680"), 3);  // the trailing zero after the point is shown
  EXPECT_EQ(printed_significant_digits("1.20e3"), 3);
  EXPECT_EQ(printed_significant_digits("1500"), 2);  // bare integer: trailing zeros are ambiguous
  EXPECT_EQ(printed_significant_digits("1500."), 4);
  EXPECT_EQ(printed_significant_digits("100000"), 1);
  EXPECT_EQ(printed_significant_digits("2139"), 4);
  EXPECT_EQ(printed_significant_digits("0.35355"), 5);
  EXPECT_EQ(printed_significant_digits("007"), 1);
  EXPECT_EQ(printed_significant_digits("+.5E+3"), 1);
  EXPECT_EQ(printed_significant_digits("0"), 0);
  EXPECT_EQ(printed_significant_digits("0.000"), 0);
  EXPECT_EQ(printed_significant_digits("10.0"), 3);
}

TEST(PrintedDecimal, LastDigitExponent) {
  EXPECT_EQ(printed_last_digit_exponent("-0.06804"), -5);
  EXPECT_EQ(printed_last_digit_exponent("1.153e-9"), -12);
  EXPECT_EQ(printed_last_digit_exponent("0.000"), -3);
  EXPECT_EQ(printed_last_digit_exponent("1500"), 2);
  EXPECT_EQ(printed_last_digit_exponent("1500."), 0);
  EXPECT_EQ(printed_last_digit_exponent("12"), 0);
  EXPECT_EQ(printed_last_digit_exponent("0"), 0);
  EXPECT_EQ(printed_last_digit_exponent("2.5E+2"), 1);
  EXPECT_EQ(printed_last_digit_exponent("6.32e-7"), -9);
}

TEST(PrintedDecimal, NonLiteralsThrowNamingTheText) {
  for (const char* bad : {"1/2", "abc", "", "1e"}) {
    try {
      (void)printed_significant_digits(bad);
      ADD_FAILURE() << "no exception for \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("\"" + std::string(bad) + "\" is not a decimal literal"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)printed_last_digit_exponent(bad), std::invalid_argument) << bad;
  }
  EXPECT_THROW((void)printed_last_digit_exponent("1e99999"), std::invalid_argument);
}

// The helpers agree with each other and with the exact value: a printed literal with n significant
// digits reads as a value whose correctly rounded n-digit decimal shows the same digits, and its last
// digit sits at 10^(printed_last_digit_exponent). Random literals, fixed seed.
TEST(PrintedDecimal, ConsistentWithExactValueAndRounding) {
  std::mt19937_64 g(20060603);
  std::uniform_int_distribution<int> digit(0, 9), len(1, 12), point(0, 13), exponent(-30, 30), coin(0, 1);
  for (int i = 0; i < 500; ++i) {
    std::string mantissa;
    const int n = len(g);
    mantissa += static_cast<char>('1' + digit(g) % 9);  // nonzero lead
    for (int k = 1; k < n; ++k) mantissa += static_cast<char>('0' + digit(g));
    const int at = std::min(point(g), n);  // the point after `at` digits
    const bool neg = coin(g) == 1;
    const int e = exponent(g);
    const std::string text = (neg ? "-" : "") + mantissa.substr(0, static_cast<std::size_t>(at)) + "." +
                             mantissa.substr(static_cast<std::size_t>(at)) + "e" + std::to_string(e);
    ASSERT_TRUE(is_decimal_literal(text)) << text;
    EXPECT_EQ(printed_significant_digits(text), n) << text;
    const int last = printed_last_digit_exponent(text);
    EXPECT_EQ(last, e - (n - at)) << text;
    // exact value = +-mantissa * 10^last
    mpz_class p10;
    mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(last)));
    mpq_class expected(mpz_class(mantissa, 10));
    expected = last >= 0 ? mpq_class(expected * p10) : mpq_class(expected / p10);
    if (neg) expected = -expected;
    const ExactValue v = parse(text);
    EXPECT_EQ(v, value(Q23(expected))) << text;
    // rounding the exact value to the shown digits reproduces them
    std::string shown = v.decimal(n);
    std::string digits;
    for (char c : shown.substr(0, shown.find('e')))
      if (c >= '0' && c <= '9') digits += c;
    digits.erase(0, digits.find_first_not_of('0'));
    EXPECT_EQ(digits, mantissa) << text << " -> " << shown;
    EXPECT_EQ(parse(shown), v) << text << " -> " << shown;
  }
}

}  // namespace
}  // namespace grainproof::exact
