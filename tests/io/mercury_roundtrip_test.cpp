// MercuryDPM files (lib/io/mercury.hpp): write -> read gives the same values to the digits written.
// With 17 significant digits a double round-trips exactly, so the comparison is exact; with fewer digits
// the value read back equals the value rounded to that many digits (formatted by an independent path,
// printf's %.*g), again compared exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "lib/io/mercury.hpp"

namespace {

using namespace grainproof;

// x rounded to `digits` significant digits, through the C library rather than fmt (which the writer uses).
double rounded(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return std::strtod(buf, nullptr);
}

// Values spread over many decades and signs, with full 53-bit mantissas (the hard case for a round trip).
class Values {
 public:
  explicit Values(unsigned seed) : rng_(seed) {}
  double next() {
    const double m = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
    const int e = std::uniform_int_distribution<int>(-14, 8)(rng_);
    return std::ldexp(m, e * 3);
  }

 private:
  std::mt19937_64 rng_;
};

io::DataSnapshot data(Values& v, std::size_t n) {
  io::DataSnapshot s;
  s.time = std::abs(v.next());
  for (auto& b : s.box) b = v.next();
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 14> p{};
    for (std::size_t k = 0; k < 13; ++k) p[k] = v.next();
    p[13] = static_cast<double>(i % 3);  // species index: an integer column
    s.particles.push_back(p);
  }
  return s;
}

io::FstatSnapshot fstat(Values& v, std::size_t n) {
  io::FstatSnapshot s;
  s.time = std::abs(v.next());
  for (auto& b : s.box) b = v.next();
  s.rmin = std::abs(v.next());
  s.rmax = std::abs(v.next());
  for (std::size_t k = 0; k < n; ++k) {
    io::FstatContact c;
    c.time = s.time;
    c.i = static_cast<long>(k);
    c.j = k % 4 == 3 ? -static_cast<long>(k % 6) - 1 : static_cast<long>(k + 7);  // walls as -w-1
    for (auto& x : c.point) x = v.next();
    c.delta = v.next(), c.deltat = v.next(), c.fn = v.next(), c.ft = v.next();
    for (auto& x : c.normal) x = v.next();
    for (auto& x : c.tangent) x = v.next();
    s.contacts.push_back(c);
  }
  return s;
}

TEST(MercuryRoundTrip, DataFileAtEachDigitCount) {
  for (int digits : {17, 10, 6}) {
    Values v(42);
    std::vector<io::DataSnapshot> in = {data(v, 7), data(v, 0), data(v, 3)};
    std::stringstream ss;
    for (const auto& s : in) io::write_data(ss, s, digits);
    const auto out = io::read_data(ss, "rt.data");
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t s = 0; s < in.size(); ++s) {
      EXPECT_EQ(out[s].format, 14);
      EXPECT_EQ(out[s].time, rounded(in[s].time, digits)) << digits;
      for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(out[s].box[k], rounded(in[s].box[k], digits));
      ASSERT_EQ(out[s].particles.size(), in[s].particles.size());
      for (std::size_t i = 0; i < in[s].particles.size(); ++i)
        for (std::size_t k = 0; k < 14; ++k)
          EXPECT_EQ(out[s].particles[i][k], k == 13 ? in[s].particles[i][k] : rounded(in[s].particles[i][k], digits))
              << "snapshot " << s << " particle " << i << " column " << k << " digits " << digits;
    }
  }
}

TEST(MercuryRoundTrip, FstatFileAtEachDigitCount) {
  for (int digits : {17, 10}) {
    Values v(7);
    std::vector<io::FstatSnapshot> in = {fstat(v, 9), fstat(v, 0), fstat(v, 4)};
    in[1].contact_point = false;  // the older marker 0 survives too
    std::stringstream ss;
    for (const auto& s : in) io::write_fstat(ss, s, digits);
    const auto out = io::read_fstat(ss, "rt.fstat");
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t s = 0; s < in.size(); ++s) {
      EXPECT_EQ(out[s].contact_point, in[s].contact_point);
      EXPECT_EQ(out[s].time, rounded(in[s].time, digits));
      EXPECT_EQ(out[s].rmin, rounded(in[s].rmin, digits));
      EXPECT_EQ(out[s].rmax, rounded(in[s].rmax, digits));
      for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(out[s].box[k], rounded(in[s].box[k], digits));
      ASSERT_EQ(out[s].contacts.size(), in[s].contacts.size());
      for (std::size_t c = 0; c < in[s].contacts.size(); ++c) {
        const auto &a = in[s].contacts[c], &b = out[s].contacts[c];
        EXPECT_EQ(b.i, a.i);
        EXPECT_EQ(b.j, a.j);
        EXPECT_EQ(b.time, rounded(a.time, digits));
        EXPECT_EQ(b.delta, rounded(a.delta, digits));
        EXPECT_EQ(b.deltat, rounded(a.deltat, digits));
        EXPECT_EQ(b.fn, rounded(a.fn, digits));
        EXPECT_EQ(b.ft, rounded(a.ft, digits));
        for (std::size_t k = 0; k < 3; ++k) {
          EXPECT_EQ(b.point[k], rounded(a.point[k], digits));
          EXPECT_EQ(b.normal[k], rounded(a.normal[k], digits));
          EXPECT_EQ(b.tangent[k], rounded(a.tangent[k], digits));
        }
      }
    }
  }
}

TEST(MercuryRoundTrip, EneFileAtEachDigitCount) {
  for (int digits : {17, 10}) {
    Values v(3);
    std::vector<io::EneRecord> in;
    for (int r = 0; r < 5; ++r) in.push_back({std::abs(v.next()), v.next(), v.next(), v.next(), v.next(), {v.next(), v.next(), v.next()}});
    std::stringstream ss;
    io::write_ene_header(ss);
    for (const auto& r : in) io::write_ene(ss, r, digits);
    const auto out = io::read_ene(ss, "rt.ene");
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t r = 0; r < in.size(); ++r) {
      EXPECT_EQ(out[r].time, rounded(in[r].time, digits));
      EXPECT_EQ(out[r].gravitational, rounded(in[r].gravitational, digits));
      EXPECT_EQ(out[r].kinetic, rounded(in[r].kinetic, digits));
      EXPECT_EQ(out[r].rotational, rounded(in[r].rotational, digits));
      EXPECT_EQ(out[r].elastic, rounded(in[r].elastic, digits));
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(out[r].center_of_mass[k], rounded(in[r].center_of_mass[k], digits));
    }
  }
}

// 10 digits (MercuryDPM's default) really lose information for these values: the test above would pass
// vacuously if the rounding never changed anything.
TEST(MercuryRoundTrip, TenDigitsDoChangeFullPrecisionValues) {
  Values v(42);
  int changed = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = v.next();
    changed += rounded(x, 10) != x;
  }
  EXPECT_GT(changed, 90);
}

}  // namespace
