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

std::string rational_str(const mpq_class& q) { return q.get_str(); }

// Evaluates x at `prec` bits; `scale` gets the largest term magnitude (to judge cancellation).
void eval_mpfr(const Q23& x, mpfr_t out, mpfr_prec_t prec, double& rel_cancel) {
  static const int radicand[4] = {1, 2, 3, 6};
  mpfr_t term, root, maxabs;
  mpfr_inits2(prec, term, root, maxabs, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_prec(out, prec);
  mpfr_set_zero(out, 1);
  mpfr_set_zero(maxabs, 1);
  for (int k = 0; k < 4; ++k) {
    const mpq_class& c = x.coeff(k);
    if (sgn(c) == 0) continue;
    mpfr_set_q(term, c.get_mpq_t(), MPFR_RNDN);
    if (k > 0) {
      mpfr_set_ui(root, static_cast<unsigned long>(radicand[k]), MPFR_RNDN);
      mpfr_sqrt(root, root, MPFR_RNDN);
      mpfr_mul(term, term, root, MPFR_RNDN);
    }
    mpfr_add(out, out, term, MPFR_RNDN);
    mpfr_abs(term, term, MPFR_RNDN);
    if (mpfr_cmp(term, maxabs) > 0) mpfr_set(maxabs, term, MPFR_RNDN);
  }
  if (mpfr_zero_p(out) || mpfr_zero_p(maxabs)) {
    rel_cancel = mpfr_zero_p(maxabs) ? 1.0 : 0.0;
  } else {
    mpfr_div(term, out, maxabs, MPFR_RNDN);
    rel_cancel = std::fabs(mpfr_get_d(term, MPFR_RNDN));
    if (rel_cancel == 0.0) rel_cancel = std::numeric_limits<double>::min();
  }
  mpfr_clears(term, root, maxabs, static_cast<mpfr_ptr>(nullptr));
}

// Evaluates x with at least `bits` correct bits relative to its own magnitude.
void eval_accurate(const Q23& x, mpfr_t out, int bits) {
  mpfr_prec_t prec = bits + 64;
  for (;;) {
    double rel = 1.0;
    eval_mpfr(x, out, prec, rel);
    if (mpfr_zero_p(out) && x.is_zero()) return;
    // Each term carries relative error <= 4 * 2^-prec; after cancellation by a factor rel, the
    // relative error of the sum is <= 16 * 2^-prec / rel.
    const double lost = rel > 0 ? -std::log2(rel) : 1e9;
    if (lost + bits + 8 < static_cast<double>(prec)) return;
    prec = static_cast<mpfr_prec_t>(lost + bits + 64) * 2;
  }
}

std::string mpfr_to_decimal(mpfr_t v, int digits) {
  if (mpfr_zero_p(v)) return "0";
  mpfr_exp_t e = 0;
  char* s = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), v, MPFR_RNDN);
  std::string m(s);
  mpfr_free_str(s);
  bool neg = !m.empty() && m[0] == '-';
  if (neg) m.erase(0, 1);
  std::string out;
  if (e > 0 && e <= digits) {
    out = m.substr(0, static_cast<size_t>(e)) + "." + m.substr(static_cast<size_t>(e));
    if (out.back() == '.') out.pop_back();
  } else if (e <= 0 && e > -20) {
    out = "0." + std::string(static_cast<size_t>(-e), '0') + m;
  } else {
    out = m.substr(0, 1) + "." + m.substr(1) + "e" + std::to_string(e - 1);
  }
  return neg ? "-" + out : out;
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

bool Q23::is_zero() const {
  return sgn(c_[0]) == 0 && sgn(c_[1]) == 0 && sgn(c_[2]) == 0 && sgn(c_[3]) == 0;
}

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
  auto fail = [&](const std::string& why) -> void {
    throw std::invalid_argument("Q23::parse: " + why + " at position " + std::to_string(i) + " in \"" + src + "\"");
  };
  auto skip = [&] {
    while (i < src.size() && std::isspace(static_cast<unsigned char>(src[i]))) ++i;
  };
  auto integer = [&]() -> mpz_class {
    std::size_t start = i;
    while (i < src.size() && std::isdigit(static_cast<unsigned char>(src[i]))) ++i;
    if (start == i) fail("expected an integer");
    return mpz_class(src.substr(start, i - start));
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
      i += 5;
      const mpz_class rad = integer();
      if (i >= src.size() || src[i] != ')') fail("expected ')'");
      ++i;
      if (rad == 2) basis = 1;
      else if (rad == 3) basis = 2;
      else if (rad == 6) basis = 3;
      else fail("only sqrt(2), sqrt(3), sqrt(6) are in the field");
    } else {
      basis = 0;
    }
    skip();
    if (i < src.size() && src[i] == '/') {
      ++i;
      skip();
      den = integer();
      if (den == 0) fail("zero denominator");
    }
    mpq_class c(sign * num, den);
    c.canonicalize();
    result.c_[static_cast<std::size_t>(basis)] += c;
    skip();
  }
  return result;
}

std::string Q23::decimal(int digits) const {
  if (is_zero()) return "0";
  mpfr_t v;
  mpfr_init2(v, 64);
  eval_accurate(*this, v, static_cast<int>(digits * 3.33) + 8);
  std::string s = mpfr_to_decimal(v, digits);
  mpfr_clear(v);
  return s;
}

double Q23::to_double() const {
  if (is_zero()) return 0.0;
  mpfr_t v;
  mpfr_init2(v, 64);
  eval_accurate(*this, v, 120);
  const double d = mpfr_get_d(v, MPFR_RNDN);
  mpfr_clear(v);
  return d;
}

std::pair<double, double> Q23::to_interval() const {
  if (is_zero()) return {0.0, 0.0};
  const double d = to_double();  // within half an ulp, with 120 bits of margin
  return {std::nextafter(d, -std::numeric_limits<double>::infinity()),
          std::nextafter(d, std::numeric_limits<double>::infinity())};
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

namespace {
void eval_pi_times(const Q23& c, mpfr_t out, int bits) {
  eval_accurate(c, out, bits);
  mpfr_t pi;
  mpfr_init2(pi, mpfr_get_prec(out));
  mpfr_const_pi(pi, MPFR_RNDN);
  mpfr_mul(out, out, pi, MPFR_RNDN);
  mpfr_clear(pi);
}
}  // namespace

std::string PiTimes::decimal(int digits) const {
  if (coefficient.is_zero()) return "0";
  mpfr_t v;
  mpfr_init2(v, 64);
  eval_pi_times(coefficient, v, static_cast<int>(digits * 3.33) + 8);
  std::string s = mpfr_to_decimal(v, digits);
  mpfr_clear(v);
  return s;
}

double PiTimes::to_double() const {
  if (coefficient.is_zero()) return 0.0;
  mpfr_t v;
  mpfr_init2(v, 64);
  eval_pi_times(coefficient, v, 120);
  const double d = mpfr_get_d(v, MPFR_RNDN);
  mpfr_clear(v);
  return d;
}

}  // namespace grainproof::exact
