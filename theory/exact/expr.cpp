#include "theory/exact/expr.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace grainproof::exact {

namespace {

// Guards against inputs that would make exact numbers explode: decimal exponents ("1e100000000") and
// powers ("2**100000000") beyond these are rejected, far above anything a printed value needs.
constexpr long max_decimal_exponent = 10000;
constexpr long max_power = 10000;
constexpr long max_pi_power = 10000;
constexpr std::size_t max_power_bits = 1 << 20;  // estimated size of a power's coefficients

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

// One unsigned decimal literal as scanned: mantissa digits around the point, and the exponent.
struct Literal {
  std::string int_digits, frac_digits;
  bool has_point = false;
  long exponent = 0;
  bool exponent_too_large = false;
  std::size_t end = 0;  // one past the literal
  std::string error;    // non-empty: malformed, at error_at
  std::size_t error_at = 0;
};

// Scans `number` of the grammar at `pos`; returns nullopt when no literal starts there.
std::optional<Literal> scan_literal(std::string_view s, std::size_t pos) {
  std::size_t i = pos;
  Literal lit;
  while (i < s.size() && is_digit(s[i])) lit.int_digits += s[i++];
  if (i < s.size() && s[i] == '.') {
    lit.has_point = true;
    ++i;
    while (i < s.size() && is_digit(s[i])) lit.frac_digits += s[i++];
  }
  if (lit.int_digits.empty() && lit.frac_digits.empty()) return std::nullopt;  // "" or "."
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool neg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    if (i >= s.size() || !is_digit(s[i])) {
      lit.error = "the digits of the exponent";
      lit.error_at = i;
      lit.end = i;
      return lit;
    }
    long e = 0;
    while (i < s.size() && is_digit(s[i])) {
      if (e <= max_decimal_exponent) e = e * 10 + (s[i] - '0');
      ++i;
    }
    if (e > max_decimal_exponent) lit.exponent_too_large = true;
    lit.exponent = neg ? -e : e;
  }
  lit.end = i;
  return lit;
}

mpz_class pow10(long n) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n));
  return p;
}

// Exact value of a scanned literal: (int_digits frac_digits) * 10^(exponent - #frac_digits).
mpq_class literal_value(const Literal& lit) {
  const std::string digits = lit.int_digits + lit.frac_digits;
  mpq_class q{mpz_class(digits, 10)};  // base 10: base 0 would read "035" as octal
  const long e = lit.exponent - static_cast<long>(lit.frac_digits.size());
  if (e >= 0) {
    q *= pow10(e);
  } else {
    q /= pow10(-e);
  }
  q.canonicalize();
  return q;
}

// A literal that must be a whole printed decimal (sign allowed), for the printed-digit helpers.
Literal whole_literal(std::string_view text, const char* where) {
  std::size_t start = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
  auto lit = scan_literal(text, start);
  if (!lit || !lit->error.empty() || lit->end != text.size())
    throw std::invalid_argument(std::string(where) + ": \"" + std::string(text) +
                                "\" is not a decimal literal (sign, digits with an optional point, "
                                "optional exponent e[+-]digits)");
  if (lit->exponent_too_large)
    throw std::invalid_argument(std::string(where) + ": \"" + std::string(text) + "\" has an exponent beyond " +
                                std::to_string(max_decimal_exponent));
  return *lit;
}

// The value during evaluation: c * pi^k. k may leave {0, 1} in between ("pi**2/pi"); only the result is
// restricted. Zero always carries k = 0.
struct Value {
  Q23 c;
  long k = 0;
  static Value of(Q23 c, long k) {
    if (c.is_zero()) k = 0;
    return {std::move(c), k};
  }
};

std::string pi_power_str(long k) { return k == 0 ? "pi^0" : k == 1 ? "pi" : "pi^" + std::to_string(k); }

// c*pi^k in the canonical radical form of c, for messages.
std::string value_str(const Value& v) {
  if (v.k == 0) return v.c.str();
  if (v.c == Q23(1)) return pi_power_str(v.k);
  return "(" + v.c.str() + ")*" + pi_power_str(v.k);
}

Q23 int_power(const Q23& base, unsigned long n) {
  Q23 result(1), b = base;
  while (n > 0) {
    if (n & 1UL) result *= b;
    n >>= 1;
    if (n > 0) b *= b;
  }
  return result;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : src_(text) {}

  ExactValue run() {
    skip();
    if (at_end()) fail(pos_, "an expression", "end of expression");
    Value v = expr();
    skip();
    if (!at_end()) fail(pos_, "an operator (+ - * / ** ^) or the end of the expression");
    if (v.k != 0 && v.k != 1) fail(0, "a value c or c*pi (pi to the power 0 or 1)", value_str(v) + " for the whole expression");
    return ExactValue{v.c, static_cast<int>(v.k)};
  }

 private:
  std::string_view src_;
  std::size_t pos_ = 0;

  bool at_end() const { return pos_ >= src_.size(); }
  void skip() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(src_[pos_]))) ++pos_;
  }
  std::string found_at(std::size_t at) const {
    if (at >= src_.size()) return "end of expression";
    const std::string_view rest = src_.substr(at, 12);
    return "\"" + std::string(rest) + (src_.size() - at > 12 ? "...\"" : "\"");
  }
  [[noreturn]] void fail(std::size_t at, const std::string& what, std::string found = {}) const {
    if (found.empty()) found = found_at(at);
    throw std::invalid_argument("parse_exact_expression(\"" + std::string(src_) + "\"): at position " + std::to_string(at) + ": expected " +
                                what + ", found " + found);
  }
  bool accept(std::string_view token) {
    skip();
    if (src_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }

  Value expr() {
    Value v = term();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (accept("+")) {
        v = add(std::move(v), term(), at, false);
      } else if (accept("-")) {
        v = add(std::move(v), term(), at, true);
      } else {
        return v;
      }
    }
  }

  Value term() {
    Value v = unary();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (accept("*")) {
        Value r = unary();
        v = Value::of(v.c * r.c, v.k + r.k);
      } else if (accept("/")) {
        Value r = unary();
        if (r.c.is_zero()) fail(at, "a nonzero divisor (division by zero)", "a divisor equal to 0");
        v = Value::of(v.c / r.c, v.k - r.k);
      } else {
        return v;
      }
    }
  }

  Value unary() {
    skip();
    if (accept("-")) {
      Value v = unary();
      return Value::of(-v.c, v.k);
    }
    if (accept("+")) return unary();
    return power();
  }

  Value power() {
    Value base = primary();
    skip();
    const std::size_t at = pos_;
    if (!accept("**") && !accept("^")) return base;
    const std::size_t exponent_at = (skip(), pos_);
    Value e = unary();  // right associative: 2**3**2 = 2**9, 2**-1 = 1/2
    if (e.k != 0 || !e.c.is_rational()) fail(exponent_at, "an integer or half-integer exponent", "exponent " + value_str(e));
    const mpq_class& q = e.c.coeff(Q23::one);
    const mpz_class& num = q.get_num();
    const mpz_class& den = q.get_den();
    if (den != 1 && den != 2) fail(exponent_at, "an integer or half-integer exponent", "exponent " + q.get_str());
    if (abs(num) > max_power) fail(exponent_at, "an exponent of magnitude at most " + std::to_string(max_power), "exponent " + q.get_str());
    const long n = num.get_si();
    Q23 b = base.c;
    long k = base.k;
    if (den == 2) {  // x**(n/2) = sqrt(x)**n
      if (k % 2 != 0) fail(at, "a base without an odd power of pi under a half-integer exponent");
      auto root = b.sqrt();
      if (!root) fail(at, "a base whose square root lies in Q(sqrt2, sqrt3)", "base " + b.str());
      b = *root;
      k /= 2;
    }
    if (n < 0 && b.is_zero()) fail(at, "a nonzero base under a negative exponent (division by zero)", "base 0");
    if (std::abs(k * n) > max_pi_power) fail(at, "a power of pi of magnitude at most " + std::to_string(max_pi_power), pi_power_str(k * n));
    std::size_t base_bits = 0;
    for (int i = 0; i < 4; ++i) {
      const mpq_class& c = b.coeff(i);
      base_bits = std::max(base_bits, mpz_sizeinbase(c.get_num().get_mpz_t(), 2) + mpz_sizeinbase(c.get_den().get_mpz_t(), 2));
    }
    if (base_bits * static_cast<std::size_t>(std::abs(n)) > max_power_bits)
      fail(at, "a power whose exact value has at most about " + std::to_string(max_power_bits) + " bits",
           "about " + std::to_string(base_bits * static_cast<std::size_t>(std::abs(n))) + " bits");
    Q23 r = int_power(b, static_cast<unsigned long>(n < 0 ? -n : n));
    if (n < 0) r = r.inverse();
    return Value::of(std::move(r), k * n);
  }

  Value primary() {
    skip();
    const std::size_t at = pos_;
    if (at_end()) fail(at, "a number, 'pi', 'sqrt(' or '('");
    const char c = src_[pos_];
    if (c == '(') {
      ++pos_;
      Value v = expr();
      if (!accept(")")) fail(pos_, "')' to close the '(' at position " + std::to_string(at));
      return v;
    }
    if (is_digit(c) || c == '.') {
      auto lit = scan_literal(src_, pos_);
      if (!lit) fail(at, "a number, 'pi', 'sqrt(' or '('");
      if (!lit->error.empty()) fail(lit->error_at, lit->error);
      if (lit->exponent_too_large) fail(at, "a decimal exponent of magnitude at most " + std::to_string(max_decimal_exponent));
      pos_ = lit->end;
      return Value::of(Q23(literal_value(*lit)), 0);
    }
    if (is_name_start(c)) {
      std::size_t end = pos_;
      while (end < src_.size() && is_name_char(src_[end])) ++end;
      const std::string_view name = src_.substr(pos_, end - pos_);
      if (name == "pi") {
        pos_ = end;
        return Value::of(Q23(1), 1);
      }
      if (name == "sqrt") {
        pos_ = end;
        if (!accept("(")) fail(pos_, "'(' after sqrt");
        Value arg = expr();
        if (!accept(")")) fail(pos_, "')' to close sqrt( at position " + std::to_string(at));
        if (arg.k % 2 != 0) fail(at, "an argument of sqrt without an odd power of pi", "sqrt(" + value_str(arg) + ")");
        if (arg.c.sign() < 0) fail(at, "a non-negative argument of sqrt", "sqrt(" + arg.c.str() + ")");
        auto root = arg.c.sqrt();
        if (!root) fail(at, "an argument of sqrt whose root lies in Q(sqrt2, sqrt3)", "sqrt(" + arg.c.str() + ")");
        return Value::of(*root, arg.k / 2);
      }
      fail(at, "a number, 'pi', 'sqrt(' or '(' (unknown name '" + std::string(name) + "')");
    }
    fail(at, "a number, 'pi', 'sqrt(' or '('");
  }

  Value add(Value a, Value b, std::size_t at, bool subtract) {
    if (!a.c.is_zero() && !b.c.is_zero() && a.k != b.k)
      fail(at, "terms of the same power of pi (the sum of " + pi_power_str(a.k) + " and " + pi_power_str(b.k) + " terms is not c*pi^k)",
           std::string(subtract ? "'-'" : "'+'"));
    const long k = a.c.is_zero() ? b.k : a.k;
    return Value::of(subtract ? a.c - b.c : a.c + b.c, k);
  }
};

}  // namespace

std::string ExactValue::str() const { return has_pi() ? as_pi_times().str() : coefficient.str(); }

std::string ExactValue::decimal(int digits) const { return has_pi() ? as_pi_times().decimal(digits) : coefficient.decimal(digits); }

double ExactValue::to_double() const { return has_pi() ? as_pi_times().to_double() : coefficient.to_double(); }

std::ostream& operator<<(std::ostream& os, const ExactValue& v) { return os << v.str(); }

ExactValue parse_exact_expression(std::string_view text) { return Parser(text).run(); }

bool is_decimal_literal(std::string_view text) {
  std::size_t start = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
  auto lit = scan_literal(text, start);
  return lit && lit->error.empty() && lit->end == text.size();
}

int printed_significant_digits(std::string_view literal) {
  const Literal lit = whole_literal(literal, "printed_significant_digits");
  std::string m = lit.int_digits + lit.frac_digits;
  const std::size_t first = m.find_first_not_of('0');
  if (first == std::string::npos) return 0;  // zero shows no significant digit
  m.erase(0, first);
  if (!lit.has_point) m.erase(m.find_last_not_of('0') + 1);  // "1500": trailing zeros are not significant
  return static_cast<int>(m.size());
}

int printed_last_digit_exponent(std::string_view literal) {
  const Literal lit = whole_literal(literal, "printed_last_digit_exponent");
  if (lit.has_point) return static_cast<int>(lit.exponent - static_cast<long>(lit.frac_digits.size()));
  const std::size_t last = lit.int_digits.find_last_not_of('0');
  const long trailing_zeros = last == std::string::npos ? 0 : static_cast<long>(lit.int_digits.size() - 1 - last);  // "0" -> 0
  return static_cast<int>(lit.exponent + trailing_zeros);
}

}  // namespace grainproof::exact
