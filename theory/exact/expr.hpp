// Exact evaluation of printed values: the thesis' numbers, written as SymPy-syntax expressions, read into
// the exact field so that a printed "1/(2*sqrt(3))" or "0.35355" can be compared with the theory exactly
// (and a printed decimal judged by the digits it shows).
//
// Grammar (whitespace between tokens is ignored; positions in messages are 0-based character offsets):
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | power
//   power   := primary (('**' | '^') unary)?          right associative, binds tighter than unary minus
//   primary := number | 'pi' | 'sqrt' '(' expr ')' | '(' expr ')'
//   number  := digits ['.' [digits]] [exponent] | '.' digits [exponent];  exponent := ('e'|'E') ['+'|'-'] digits
// Numbers are exact rationals ("0.35355" = 7071/20000, "6.32e-7" = 79/125000000). Exponents of '**' must
// evaluate to an integer or a half-integer (x**(1/2) = sqrt(x)); sqrt must have its root in the field.
#pragma once

#include "theory/exact/q23.hpp"

#include <iosfwd>
#include <string>
#include <string_view>

namespace grainproof::exact {

// coefficient * pi^pi_power with pi_power 0 or 1 (pi stays symbolic: sphere volumes, packing fractions).
// Zero is always stored with pi_power 0, so equality is structural.
struct ExactValue {
  Q23 coefficient;
  int pi_power = 0;

  bool has_pi() const { return pi_power == 1; }
  PiTimes as_pi_times() const { return PiTimes{coefficient}; }  // meaningful when has_pi()
  std::string str() const;                                      // "sqrt(2)/24", "pi*sqrt(2)/6"
  std::string decimal(int digits = 30) const;                   // correctly rounded, see Q23::decimal
  double to_double() const;                                     // correctly rounded
  friend bool operator==(const ExactValue&, const ExactValue&) = default;
};

std::ostream& operator<<(std::ostream& os, const ExactValue& v);

// Evaluates `text` exactly. Throws std::invalid_argument naming the expression, the position and what
// was expected (also for division by zero, a root outside the field, sums of pi^0 and pi^1 terms, and a
// result pi^k with k other than 0 or 1).
ExactValue parse_exact_expression(std::string_view text);

// True for a printed decimal: an optional sign, then `number` of the grammar above, nothing else (no
// whitespace). "-0.06804", "1.153e-9", "12", "+.5E+3" are; "1/2", "1e", " 1", "." are not.
bool is_decimal_literal(std::string_view text);

// Significant digits a printed decimal shows: leading zeros never count; trailing zeros count when the
// mantissa has a decimal point ("0.0680" -> 3, "1.20e3" -> 3), not in a bare integer ("1500" -> 2,
// "1500." -> 4); zero ("0", "0.000") shows none -> 0. Throws std::invalid_argument unless
// is_decimal_literal(literal).
int printed_significant_digits(std::string_view literal);

// The power of ten of the last digit a printed decimal shows, so that "agrees to the printed digits"
// means |x - printed| <= 10^e / 2: "-0.06804" -> -5, "1.153e-9" -> -12, "0.000" -> -3, "1500" -> 2
// (same convention for trailing zeros as above). Throws std::invalid_argument unless is_decimal_literal.
int printed_last_digit_exponent(std::string_view literal);

}  // namespace grainproof::exact
