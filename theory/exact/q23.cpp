#include "theory/exact/q23.hpp"

#include <mpfr.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace grainproof::exact {

namespace {

// Sign of u + v*sqrt(2), u, v rational.
int sign_q2(const mpq_class& u, const mpq_class& v) {
  const int su = sgn(u), sv = sgn(v);
  if (sv == 0) return su;
  if (su == 0 || su == sv) return su == 0 ? sv : su;
  // opposite signs: compare u^2 with 2 v^2
  const mpq_class d = u * u - 2 * v * v;
  return su * sgn(d);
}

// Elements of Q(sqrt2) as pairs (u, v) = u + v sqrt2.
struct Q2 {
  mpq_class u, v;
  Q2 operator*(const Q2& o) const { return {u * o.u + 2 * v * o.v, u * o.v + v * o.u}; }
  Q2 operator-(const Q2& o) const { return {u - o.u, v - o.v}; }
  Q2 operator+(const Q2& o) const { return {u + o.u, v + o.v}; }
  bool zero() const { return sgn(u) == 0 && sgn(v) == 0; }
  int sign() const { return sign_q2(u, v); }
};

std::optional<mpq_class> sqrt_rational(const mpq_class& q) {
  if (sgn(q) < 0) return std::nullopt;
  const mpz_class& n = q.get_num();
  const mpz_class& d = q.get_den();
  if (!mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return std::nullopt;
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), d.get_mpz_t());
  mpq_class r(rn, rd);
  r.canonicalize();
  return r;
}

// Square root in Q(sqrt2) if it exists (any sign).
std::optional<Q2> sqrt_q2(const Q2& x) {
  if (x.zero()) return Q2{0, 0};
  if (sgn(x.v) == 0) {
    if (auto r = sqrt_rational(x.u)) return Q2{*r, 0};
    if (auto s = sqrt_rational(x.u / 2)) return Q2{0, *s};
    return std::nullopt;
  }
  // (r + s sqrt2)^2 = r^2 + 2 s^2 + 2 r s sqrt2  =>  r^2 = (u +- sqrt(u^2 - 2 v^2)) / 2
  auto disc = sqrt_rational(x.u * x.u - 2 * x.v * x.v);
  if (!disc) return std::nullopt;
  for (int pm : {1, -1}) {
    auto r = sqrt_rational((x.u + pm * *disc) / 2);
    if (!r || sgn(*r) == 0) continue;
    Q2 y{*r, x.v / (2 * *r)};
    if ((y * y - x).zero()) return y;
  }
  return std::nullopt;
}

// RAII holder of one MPFR number.
struct Mpfr {
  mpfr_t v;
  explicit Mpfr(mpfr_prec_t prec) { mpfr_init2(v, prec); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  ~Mpfr() { mpfr_clear(v); }
};

// Encloses x (times pi when `times_pi`) in [lo, hi] by directed rounding at `prec` bits: every
// operation rounds towards the side of the bound it feeds, so lo <= x <= hi holds rigorously.
// Dyadic rationals whose numerator fits in `prec` bits come out exact (lo = hi = x).
void enclose(const Q23& x, bool times_pi, mpfr_prec_t prec, mpfr_t lo, mpfr_t hi) {
  static const unsigned long radicand[4] = {1, 2, 3, 6};
  Mpfr c_lo(prec), c_hi(prec), r_lo(prec), r_hi(prec), t(prec);
  mpfr_set_prec(lo, prec);
  mpfr_set_prec(hi, prec);
  mpfr_set_zero(lo, 1);
  mpfr_set_zero(hi, 1);
  for (int k = 0; k < 4; ++k) {
    const mpq_class& c = x.coeff(k);
    if (sgn(c) == 0) continue;
    mpfr_set_q(c_lo.v, c.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(c_hi.v, c.get_mpq_t(), MPFR_RNDU);
    mpfr_set_ui(r_lo.v, radicand[k], MPFR_RNDN);  // exact (small integers)
    mpfr_set_ui(r_hi.v, radicand[k], MPFR_RNDN);
    mpfr_sqrt(r_lo.v, r_lo.v, MPFR_RNDD);
    mpfr_sqrt(r_hi.v, r_hi.v, MPFR_RNDU);
    // c >= 0: [c_lo r_lo, c_hi r_hi]; c < 0: [c_lo r_hi, c_hi r_lo] (r > 0 throughout).
    const bool neg = sgn(c) < 0;
    mpfr_mul(t.v, c_lo.v, neg ? r_hi.v : r_lo.v, MPFR_RNDD);
    mpfr_add(lo, lo, t.v, MPFR_RNDD);
    mpfr_mul(t.v, c_hi.v, neg ? r_lo.v : r_hi.v, MPFR_RNDU);
    mpfr_add(hi, hi, t.v, MPFR_RNDU);
  }
  if (!times_pi) return;
  Mpfr pi_lo(prec), pi_hi(prec);
  mpfr_const_pi(pi_lo.v, MPFR_RNDD);
  mpfr_const_pi(pi_hi.v, MPFR_RNDU);
  // [lo, hi] * [pi_lo, pi_hi] with pi_lo > 0: the extreme products depend on the signs of lo and hi.
  mpfr_mul(lo, lo, mpfr_sgn(lo) >= 0 ? pi_lo.v : pi_hi.v, MPFR_RNDD);
  mpfr_mul(hi, hi, mpfr_sgn(hi) >= 0 ? pi_hi.v : pi_lo.v, MPFR_RNDU);
}

// Ziv's strategy: tighten the enclosure until `accept(lo, hi)` can decide; it returns nullopt while the
// interval still straddles a rounding boundary. Terminates whenever the result is not exactly on a
// boundary, which the callers guarantee (irrational values; rationals take exact paths).
template <class Accept>
auto refine(const Q23& x, bool times_pi, Accept accept) {
  Mpfr lo(64), hi(64);
  for (mpfr_prec_t prec = 128;; prec *= 2) {
    enclose(x, times_pi, prec, lo.v, hi.v);
    if (auto r = accept(lo.v, hi.v)) return *r;
  }
}

// A decimal rounded to `digits` significant digits: sign, the digit string and the exponent e such
// that |value| ~ 0.d1d2d3... * 10^e (mpfr_get_str convention).
struct Decimal {
  bool neg = false;
  std::string digits;
  long exponent = 0;
  bool operator==(const Decimal&) const = default;
};

Decimal mpfr_decimal(mpfr_t v, int digits) {
  mpfr_exp_t e = 0;
  char* s = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), v, MPFR_RNDN);
  Decimal d;
  d.digits = s;
  mpfr_free_str(s);
  d.neg = !d.digits.empty() && d.digits[0] == '-';
  if (d.neg) d.digits.erase(0, 1);
  d.exponent = static_cast<long>(e);
  return d;
}

// Exact decimal rounding of a nonzero rational (round half to even, like MPFR's RNDN).
Decimal rational_decimal(const mpq_class& q, int digits) {
  Decimal d;
  d.neg = sgn(q) < 0;
  const mpq_class a = abs(q);
  // exponent E with 10^(E-1) <= a < 10^E, from the sizes of numerator and denominator, then corrected
  long e = static_cast<long>(mpz_sizeinbase(a.get_num().get_mpz_t(), 10)) - static_cast<long>(mpz_sizeinbase(a.get_den().get_mpz_t(), 10));
  auto pow10 = [](long n) {
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n));
    return mpq_class(p);
  };
  auto scaled = [&](long n) { return n >= 0 ? mpq_class(a * pow10(n)) : mpq_class(a / pow10(-n)); };
  while (scaled(-e) >= 1) ++e;             // a / 10^e < 1
  while (scaled(1 - e) < 1) --e;           // a / 10^(e-1) >= 1
  const mpq_class m = scaled(digits - e);  // in [10^(digits-1), 10^digits)
  mpz_class n = m.get_num() / m.get_den();
  const mpq_class frac = m - mpq_class(n);
  const int half = cmp(frac, mpq_class(1, 2));
  if (half > 0 || (half == 0 && mpz_odd_p(n.get_mpz_t()))) ++n;
  d.digits = n.get_str();
  if (static_cast<long>(d.digits.size()) > digits) {  // rounded up to 10^digits
    d.digits.pop_back();
    ++e;
  }
  d.exponent = e;
  return d;
}

std::string format_decimal(const Decimal& d) {
  const std::string& m = d.digits;
  const long e = d.exponent;
  const long n = static_cast<long>(m.size());
  std::string out;
  if (e > 0 && e <= n) {
    out = m.substr(0, static_cast<size_t>(e)) + "." + m.substr(static_cast<size_t>(e));
    if (out.back() == '.') out.pop_back();
  } else if (e <= 0 && e > -20) {
    out = "0." + std::string(static_cast<size_t>(-e), '0') + m;
  } else {
    out = m.substr(0, 1) + (n > 1 ? "." + m.substr(1) : std::string()) + "e" + std::to_string(e - 1);
  }
  return d.neg ? "-" + out : out;
}

void check_digits(const char* where, int digits) {
  if (digits < 1) throw std::invalid_argument(std::string(where) + ": digits = " + std::to_string(digits) + ", must be at least 1");
}

// Correctly rounded decimal of x (times pi when `times_pi`).
std::string decimal_of(const Q23& x, bool times_pi, int digits) {
  if (x.is_zero()) return "0";
  if (!times_pi && x.is_rational()) return format_decimal(rational_decimal(x.coeff(Q23::one), digits));
  // Irrational: never exactly on a decimal rounding boundary, so the refinement terminates.
  return format_decimal(refine(x, times_pi, [&](mpfr_t lo, mpfr_t hi) -> std::optional<Decimal> {
    Decimal a = mpfr_decimal(lo, digits), b = mpfr_decimal(hi, digits);
    if (a == b) return a;
    return std::nullopt;
  }));
}

// Correctly rounded double of x (times pi when `times_pi`). A double rounding boundary (midpoint of
// two doubles) is a dyadic rational, which the enclosure represents exactly once prec is large enough.
double double_of(const Q23& x, bool times_pi) {
  if (x.is_zero()) return 0.0;
  return refine(x, times_pi, [](mpfr_t lo, mpfr_t hi) -> std::optional<double> {
    const double a = mpfr_get_d(lo, MPFR_RNDN), b = mpfr_get_d(hi, MPFR_RNDN);
    if (a == b) return a;
    return std::nullopt;
  });
}

}  // namespace

Q23::Q23(mpq_class a, mpq_class b, mpq_class c, mpq_class d) : c_{std::move(a), std::move(b), std::move(c), std::move(d)} {
  for (auto& x : c_) x.canonicalize();
}

Q23 Q23::rational(long num, long den) {
  if (den == 0) throw std::domain_error("Q23::rational: zero denominator");
  mpq_class q(num, den);
  q.canonicalize();
  return Q23(q);
}

bool Q23::is_zero() const { return sgn(c_[0]) == 0 && sgn(c_[1]) == 0 && sgn(c_[2]) == 0 && sgn(c_[3]) == 0; }

bool Q23::is_rational() const { return sgn(c_[1]) == 0 && sgn(c_[2]) == 0 && sgn(c_[3]) == 0; }

int Q23::sign() const {
  // x = p + q sqrt3 with p = a + b sqrt2, q = c + d sqrt2.
  const int sp = sign_q2(c_[0], c_[1]);
  const int sq = sign_q2(c_[2], c_[3]);
  if (sq == 0) return sp;
  if (sp == 0) return sq;
  if (sp == sq) return sp;
  const Q2 p{c_[0], c_[1]}, q{c_[2], c_[3]};
  const Q2 d = p * p - Q2{3, 0} * (q * q);  // p^2 - 3 q^2
  return sp * d.sign();
}

Q23 Q23::operator-() const { return {-c_[0], -c_[1], -c_[2], -c_[3]}; }

Q23& Q23::operator+=(const Q23& o) {
  for (std::size_t i = 0; i < 4; ++i) c_[i] += o.c_[i];
  return *this;
}

Q23& Q23::operator-=(const Q23& o) {
  for (std::size_t i = 0; i < 4; ++i) c_[i] -= o.c_[i];
  return *this;
}

Q23& Q23::operator*=(const Q23& o) {
  const auto& [a, b, c, d] = c_;
  const auto& [e, f, g, h] = o.c_;
  // sqrt2*sqrt3 = sqrt6, sqrt2*sqrt6 = 2 sqrt3, sqrt3*sqrt6 = 3 sqrt2
  mpq_class n0 = a * e + 2 * b * f + 3 * c * g + 6 * d * h;
  mpq_class n1 = a * f + b * e + 3 * (c * h + d * g);
  mpq_class n2 = a * g + c * e + 2 * (b * h + d * f);
  mpq_class n3 = a * h + d * e + b * g + c * f;
  c_ = {std::move(n0), std::move(n1), std::move(n2), std::move(n3)};
  return *this;
}

Q23 Q23::inverse() const {
  if (is_zero()) throw std::domain_error("Q23: division by zero");
  // x = p + q sqrt3; x (p - q sqrt3) = r = p^2 - 3 q^2 in Q(sqrt2); r (s - t sqrt2) = s^2 - 2 t^2 in Q.
  const Q2 p{c_[0], c_[1]}, q{c_[2], c_[3]};
  const Q2 r = p * p - Q2{3, 0} * (q * q);
  const mpq_class norm = r.u * r.u - 2 * r.v * r.v;
  const Q23 conj3(c_[0], c_[1], -c_[2], -c_[3]);
  const Q23 conj2(r.u, -r.v, 0, 0);
  Q23 out = conj3 * conj2;
  for (auto& x : out.c_) x /= norm;
  return out;
}

Q23& Q23::operator/=(const Q23& o) { return *this *= o.inverse(); }

std::optional<Q23> Q23::sqrt() const {
  const int s = sign();
  if (s < 0) return std::nullopt;
  if (s == 0) return Q23();
  const Q2 p{c_[0], c_[1]}, q{c_[2], c_[3]};
  std::optional<Q23> root;
  if (q.zero()) {
    if (auto r = sqrt_q2(p)) {
      root = Q23(r->u, r->v, 0, 0);
    } else {
      // y = s sqrt3 with 3 s^2 = p
      Q2 p3{p.u / 3, p.v / 3};
      if (auto t = sqrt_q2(p3)) root = Q23(0, 0, t->u, t->v);  // (u + v sqrt2) sqrt3 = u sqrt3 + v sqrt6
    }
  } else {
    // (r + s sqrt3)^2 = r^2 + 3 s^2 + 2 r s sqrt3, r, s in Q(sqrt2): r^2 = (p +- sqrt(p^2 - 3 q^2)) / 2
    if (auto disc = sqrt_q2(p * p - Q2{3, 0} * (q * q))) {
      for (int pm : {1, -1}) {
        Q2 r2{(p.u + pm * disc->u) / 2, (p.v + pm * disc->v) / 2};
        auto r = sqrt_q2(r2);
        if (!r || r->zero()) continue;
        const Q23 rr(r->u, r->v, 0, 0);
        const Q23 ss = Q23(q.u, q.v, 0, 0) / (Q23(2) * rr);  // s = q / (2 r), in Q(sqrt2)
        const Q23 y = rr + ss * sqrt3();
        if (y * y == *this) {
          root = y;
          break;
        }
      }
    }
  }
  if (root && root->sign() < 0) root = -*root;
  if (root && *root * *root != *this) return std::nullopt;
  return root;
}

Q23 sqrt_exact(const Q23& x) {
  auto r = x.sqrt();
  if (!r) throw std::domain_error("sqrt_exact: sqrt(" + x.str() + ") is not in Q(sqrt2, sqrt3)");
  return *r;
}

std::string Q23::str() const {
  static const char* radical[4] = {"", "sqrt(2)", "sqrt(3)", "sqrt(6)"};
  std::string out;
  for (int k = 0; k < 4; ++k) {
    const mpq_class& c = c_[static_cast<std::size_t>(k)];
    if (sgn(c) == 0) continue;
    const bool neg = sgn(c) < 0;
    const mpz_class num = abs(c.get_num());
    const mpz_class& den = c.get_den();
    std::string term;
    if (k == 0) {
      term = num.get_str() + (den == 1 ? "" : "/" + den.get_str());
    } else {
      term = (num == 1 ? std::string() : num.get_str() + "*") + radical[k] + (den == 1 ? "" : "/" + den.get_str());
    }
    if (out.empty()) {
      out = (neg ? "-" : "") + term;
    } else {
      out += (neg ? " - " : " + ") + term;
    }
  }
  return out.empty() ? "0" : out;
}

Q23 Q23::parse(std::string_view text) {
  const std::string src(text);
  std::size_t i = 0;
  // Names the whole text, the 0-based position and the offending rest of the text.
  auto fail = [&](const std::string& why) -> void {
    const std::string rest =
        i < src.size() ? "\"" + src.substr(i, 20) + (src.size() - i > 20 ? "...\"" : "\"") : std::string("end of text");
    throw std::invalid_argument("Q23::parse(\"" + src + "\"): " + why + " at position " + std::to_string(i) + ", found " + rest);
  };
  auto skip = [&] {
    while (i < src.size() && std::isspace(static_cast<unsigned char>(src[i]))) ++i;
  };
  auto integer = [&]() -> mpz_class {
    std::size_t start = i;
    while (i < src.size() && std::isdigit(static_cast<unsigned char>(src[i]))) ++i;
    if (start == i) fail("expected an integer");
    return mpz_class(src.substr(start, i - start), 10);  // base 10: base 0 would read "010" as octal
  };
  Q23 result;
  bool first = true;
  skip();
  if (i == src.size()) fail("empty number");
  while (i < src.size()) {
    int sign = 1;
    skip();
    if (i < src.size() && (src[i] == '+' || src[i] == '-')) {
      sign = src[i] == '-' ? -1 : 1;
      ++i;
      skip();
    } else if (!first) {
      fail("expected '+' or '-' between terms");
    }
    first = false;
    mpz_class num = 1, den = 1;
    int basis = 0;
    bool have_num = false;
    if (i < src.size() && std::isdigit(static_cast<unsigned char>(src[i]))) {
      num = integer();
      have_num = true;
      skip();
      if (i < src.size() && src[i] == '*') {
        ++i;
        skip();
      } else {
        basis = -1;  // plain rational, maybe followed by /den
      }
    }
    if (basis != -1) {
      if (src.compare(i, 5, "sqrt(") != 0) {
        if (have_num) fail("expected sqrt( after '*'");
        fail("expected a number or sqrt(");
      }
      const std::size_t radical_at = i;
      i += 5;
      const mpz_class rad = integer();
      if (i >= src.size() || src[i] != ')') fail("expected ')'");
      ++i;
      if (rad == 2)
        basis = 1;
      else if (rad == 3)
        basis = 2;
      else if (rad == 6)
        basis = 3;
      else {
        i = radical_at;
        fail("only sqrt(2), sqrt(3), sqrt(6) are in the field");
      }
    } else {
      basis = 0;
    }
    skip();
    if (i < src.size() && src[i] == '/') {
      ++i;
      skip();
      const std::size_t den_at = i;
      den = integer();
      if (den == 0) {
        i = den_at;
        fail("zero denominator");
      }
    }
    mpq_class c(sign * num, den);
    c.canonicalize();
    result.c_[static_cast<std::size_t>(basis)] += c;
    skip();
  }
  return result;
}

std::string Q23::decimal(int digits) const {
  check_digits("Q23::decimal", digits);
  return decimal_of(*this, false, digits);
}

double Q23::to_double() const { return double_of(*this, false); }

std::pair<double, double> Q23::to_interval() const {
  if (is_zero()) return {0.0, 0.0};
  // Tighten until lo and hi lie between the same two adjacent doubles (or coincide with one); then
  // [round_down(lo), round_up(hi)] is at most one ulp wide.
  return refine(*this, false, [](mpfr_t lo, mpfr_t hi) -> std::optional<std::pair<double, double>> {
    const double a = mpfr_get_d(lo, MPFR_RNDD), b = mpfr_get_d(hi, MPFR_RNDD);
    if (a != b) return std::nullopt;
    return std::pair<double, double>{a, mpfr_get_d(hi, MPFR_RNDU)};
  });
}

bool Q23::CoeffLess::operator()(const Q23& a, const Q23& b) const {
  for (std::size_t i = 0; i < 4; ++i) {
    const int c = cmp(a.c_[i], b.c_[i]);
    if (c != 0) return c < 0;
  }
  return false;
}

std::ostream& operator<<(std::ostream& os, const Q23& x) { return os << x.str(); }

std::string PiTimes::str() const {
  if (coefficient.is_zero()) return "0";
  int nonzero = 0, basis = 0;
  for (int k = 0; k < 4; ++k)
    if (sgn(coefficient.coeff(k)) != 0) ++nonzero, basis = k;
  if (nonzero > 1) return "pi*(" + coefficient.str() + ")";
  // one term c*sqrt(k): "pi", "-pi/3", "pi*sqrt(2)/6", "5*pi*sqrt(2)/12"
  static const char* radical[4] = {"", "*sqrt(2)", "*sqrt(3)", "*sqrt(6)"};
  const mpq_class& c = coefficient.coeff(basis);
  const mpz_class num = abs(c.get_num());
  const mpz_class& den = c.get_den();
  return std::string(sgn(c) < 0 ? "-" : "") + (num == 1 ? "" : num.get_str() + "*") + "pi" + radical[basis] +
         (den == 1 ? "" : "/" + den.get_str());
}

std::string PiTimes::decimal(int digits) const {
  check_digits("PiTimes::decimal", digits);
  return decimal_of(coefficient, true, digits);
}

double PiTimes::to_double() const { return double_of(coefficient, true); }

}  // namespace grainproof::exact
