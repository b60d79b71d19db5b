// The exact 2D lattices hex2d and square2d (theory/lattice2d): normals, fabric, EMT (eq. 74 in 2D), energy density,
// packings (brute-force counts from the positions of the scene keys), Bagi's complementary and Satake's dual vectors.
// Every comparison is exact (Q(sqrt2, sqrt3)); the SymPy oracle (tests/oracle/lattice2d_oracle.py) re-derives the
// numbers independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "theory/lattice2d/cells2d.hpp"
#include "theory/lattice2d/counts2d.hpp"
#include "theory/lattice2d/emt2d.hpp"
#include "theory/output/lattice2d_document.hpp"
#include "theory/output/packing_document.hpp"

using namespace grainproof::theory::lattice2d;
using grainproof::exact::Q23;
namespace theory = grainproof::theory;

namespace {
const Q23 r3 = Q23::sqrt3();

// C'_ijkl = R_ia R_jb R_kc R_ld C_abcd on the 2D Voigt matrix (tensor components).
Voigt3 rotate(const Voigt3& C, const M2& R) {
  auto index = [](std::size_t i, std::size_t j) { return i == j ? i : std::size_t{2}; };
  Voigt3 out;
  for (std::size_t I = 0; I < 3; ++I)
    for (std::size_t J = 0; J < 3; ++J) {
      const auto [i, j] = voigt2_pairs[I];
      const auto [k, l] = voigt2_pairs[J];
      Q23 s(0);
      for (std::size_t a = 0; a < 2; ++a)
        for (std::size_t b = 0; b < 2; ++b)
          for (std::size_t c = 0; c < 2; ++c)
            for (std::size_t d = 0; d < 2; ++d) s += R(i, a) * R(j, b) * R(k, c) * R(l, d) * C(index(a, b), index(c, d));
      out(I, J) = s;
    }
  return out;
}

M2 rotation(const Q23& c, const Q23& s) {
  M2 R;
  R(0, 0) = c, R(0, 1) = -s, R(1, 0) = s, R(1, 1) = c;
  return R;
}

M2 identity_times(const Q23& x) { return M2::identity() * x; }
}  // namespace

TEST(Lattice2d, NormalsAreTheUnitNeighboursCounterClockwise) {
  const auto hex = contact_normals(Lattice::hex2d);
  ASSERT_EQ(hex.size(), 6u);
  EXPECT_EQ(coordination_number(Lattice::hex2d), 6u);
  EXPECT_EQ(coordination_number(Lattice::square2d), 4u);
  const std::vector<V2> expected{{Q23(1), Q23(0)},  {Q23::rational(1, 2), r3 / Q23(2)},   {Q23::rational(-1, 2), r3 / Q23(2)},
                                 {Q23(-1), Q23(0)}, {Q23::rational(-1, 2), -r3 / Q23(2)}, {Q23::rational(1, 2), -r3 / Q23(2)}};
  EXPECT_EQ(hex, expected);
  const std::vector<V2> square{{Q23(1), Q23(0)}, {Q23(0), Q23(1)}, {Q23(-1), Q23(0)}, {Q23(0), Q23(-1)}};
  EXPECT_EQ(contact_normals(Lattice::square2d), square);
  EXPECT_EQ(contact_labels(Lattice::hex2d).back(), "1-7");
  for (const Lattice L : all_lattices) {
    std::size_t own = 0;
    for (const V2& n : contact_normals(L)) {
      EXPECT_EQ(norm2(n), Q23(1));
      own += is_own_contact(n) ? 1 : 0;
      const auto all = contact_normals(L);
      EXPECT_NE(std::find(all.begin(), all.end(), -n), all.end()) << "a Bravais lattice is centrosymmetric";
    }
    EXPECT_EQ(2 * own, coordination_number(L)) << "each contact is the own contact of exactly one of its disks";
  }
}

TEST(Lattice2d, CellAreaAndAreaFraction) {
  EXPECT_EQ(cell_area(Lattice::hex2d), r3 / Q23(2));
  EXPECT_EQ(cell_area(Lattice::square2d), Q23(1));
  // a = l/2 (delta = 0): pi/(2 sqrt3) and pi/4
  EXPECT_EQ(lattice_area_fraction(Lattice::hex2d, mpq_class(1, 2), 0).coefficient, r3 / Q23(6));
  EXPECT_EQ(lattice_area_fraction(Lattice::square2d, mpq_class(1, 2), 0).coefficient, Q23::rational(1, 4));
  // the thesis' a = 1.07 mm, delta = 1 um: pi a^2 / (A l^2)
  const mpq_class a(107, 100000), d(1, 1000000), l = 2 * a - d;
  EXPECT_EQ(lattice_area_fraction(Lattice::hex2d, a, d).coefficient, Q23(mpq_class(a * a / (l * l))) * Q23(2) / r3);
}

TEST(Lattice2d, FabricTensors) {
  for (const Lattice L : all_lattices) {
    const Q23 Z(static_cast<long>(coordination_number(L)));
    EXPECT_EQ(fabric_sum(L), identity_times(Z / Q23(2)));
    EXPECT_EQ(fabric_tensor(L), identity_times(Q23::rational(1, 2)));
  }
  const Voigt3 F = fabric_voigt(Lattice::hex2d);  // hand: sum n1^4 = 2 + 4/16, sum n1^2 n2^2 = 4 * 3/16
  EXPECT_EQ(F(0, 0), Q23::rational(9, 4));
  EXPECT_EQ(F(1, 1), Q23::rational(9, 4));
  EXPECT_EQ(F(0, 1), Q23::rational(3, 4));
  EXPECT_EQ(F(2, 2), Q23::rational(3, 4));
  EXPECT_EQ(F(0, 2), Q23(0));
}

TEST(Lattice2d, AffineEmtIsEq74OverOneCell) {
  for (const Lattice L : all_lattices) {
    // each contact once = half a disk's contacts, area A per disk: C = fabric_voigt / (2 A)
    EXPECT_EQ(elasticity(L).affine, fabric_voigt(L) * (Q23(1) / (Q23(2) * cell_area(L))));
  }
  const Voigt3 C = elasticity(Lattice::hex2d).affine;
  EXPECT_EQ(C(0, 0), Q23(3) * r3 / Q23(4));
  EXPECT_EQ(C(0, 1), r3 / Q23(4));
  EXPECT_EQ(C(0, 0), Q23(3) * C(0, 1));                   // derived, the relation of the brief
  EXPECT_EQ(C(2, 2), C(0, 1));                            // C66 = C12
  EXPECT_EQ(C(2, 2), (C(0, 0) - C(0, 1)) / Q23(2));       // 2D isotropy
  const Voigt3 S = elasticity(Lattice::square2d).affine;  // C11 = C22 = k, no C12, no shear stiffness
  Voigt3 expected;
  expected(0, 0) = expected(1, 1) = Q23(1);
  EXPECT_EQ(S, expected);
}

TEST(Lattice2d, HexIsIsotropicSquareIsNot) {
  // rotation by 45 degrees (cos = sin = sqrt2/2) and by 30 degrees: none is a symmetry of either lattice
  const M2 r45 = rotation(Q23::sqrt2() / Q23(2), Q23::sqrt2() / Q23(2));
  const M2 r30 = rotation(r3 / Q23(2), Q23::rational(1, 2));
  const Voigt3 hex = elasticity(Lattice::hex2d).affine, sq = elasticity(Lattice::square2d).affine;
  EXPECT_EQ(rotate(hex, r45), hex);
  EXPECT_EQ(rotate(hex, r30), hex);
  EXPECT_NE(rotate(sq, r45), sq);
  EXPECT_EQ(rotate(sq, rotation(Q23(0), Q23(1))), sq);  // 90 degrees is a symmetry of the square
}

TEST(Lattice2d, PrestressedEmtIsLinearInX) {
  for (const Lattice L : all_lattices) {
    const Q23 x = Q23::rational(1, 2139);
    const auto e0 = elasticity(L), e1 = elasticity(L, x), e2 = elasticity(L, Q23(2) * x);
    EXPECT_EQ(e2.affine - e1.affine, e1.affine - e0.affine);
    EXPECT_EQ(e0.affine_cauchy, e0.affine) << "without pre-stress the Cauchy tangent is the EMT";
    // sigma0 = -(x / A) sum_once n n = -(x Z / (4 A)) I: isotropic pressure
    EXPECT_EQ(e1.prestress, identity_times(-x * Q23(static_cast<long>(coordination_number(L))) / (Q23(4) * cell_area(L))));
    // dsigma_11/deps_22 = C_1122 - sigma0_11 (the area change divides the stress)
    EXPECT_EQ(e1.affine_cauchy(0, 1), e1.affine(0, 1) - e1.prestress(0, 0));
  }
}

TEST(Lattice2d, AffineStrainLeavesEveryDiskInEquilibrium) {
  // Why relaxed = affine (one disk per cell): the force change on disk 1 under a homogeneous strain E is
  // sum over all its contacts of H(n) (E n), H = n n - x (I - n n); the contacts come in pairs n, -n, which cancel.
  for (const Lattice L : all_lattices)
    for (const Q23& x : {Q23(0), Q23::rational(1, 2139)})
      for (std::size_t I = 0; I < 3; ++I) {
        V2 force;
        for (const V2& n : contact_normals(L)) {
          const M2 H = outer(n, n) - x * (M2::identity() - outer(n, n));
          force += H * (unit_voigt_strain(I) * n);
        }
        EXPECT_EQ(force, (V2{Q23(0), Q23(0)})) << name(L) << " Voigt " << I;
      }
}

TEST(Lattice2d, EnergyDensity) {
  const EnergyDensity hex = energy_density(Lattice::hex2d), sq = energy_density(Lattice::square2d);
  EXPECT_EQ(hex.coefficient, r3);  // 3 contacts of k delta^2/2 on sqrt3/2 l^2
  EXPECT_EQ(sq.coefficient, Q23(1));
  for (const auto& e : {hex, sq}) {
    EXPECT_EQ(e.cell_total, e.from_contact_count);  // eq. (112) = eq. (115)
    EXPECT_EQ(e.per_contact, Q23::rational(1, 2));
  }
}

namespace {
// The positions of the scene keys (shared interfaces of this round), exact, metres: n disks a row at spacing l, p
// rows h l apart, hex2d odd rows shifted by l/2. Counts pairs at distance exactly l and disks exactly a - delta from
// the walls of the packing: an independent count of the formulas of counts2d.cpp.
struct BruteCounts {
  long long pairs = 0;
  std::array<long long, 4> walls{0, 0, 0, 0};
};
BruteCounts brute_force(const Packing& P, const mpq_class& a, const mpq_class& delta) {
  const Q23 l(mpq_class(2 * a - delta)), h = P.lattice == Lattice::hex2d ? r3 / Q23(2) : Q23(1), gap(mpq_class(a - delta));
  std::vector<V2> x;
  for (int j = 0; j < P.size.p; ++j)
    for (int i = 0; i < P.size.n; ++i)
      x.push_back({l * (Q23(i) + (P.lattice == Lattice::hex2d && j % 2 == 1 ? Q23::rational(1, 2) : Q23(0))), l * h * Q23(j)});
  BruteCounts c;
  const Q23 lx = P.box[0], ly = P.box[1];
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      V2 d = x[j] - x[i];
      if (P.periodic) {  // minimum image
        while (d.x > lx / Q23(2)) d.x -= lx;
        while (d.x < -lx / Q23(2)) d.x += lx;
        while (d.y > ly / Q23(2)) d.y -= ly;
        while (d.y < -ly / Q23(2)) d.y += ly;
      }
      const Q23 d2 = norm2(d);
      EXPECT_TRUE(d2 >= l * l) << "no two disks closer than l";
      if (d2 == l * l) ++c.pairs;
    }
    if (!P.periodic) {  // walls at -gap and L - gap from the first centre
      const Q23 lo_x = -gap, hi_x = lx - gap, lo_y = -gap, hi_y = ly - gap;
      EXPECT_TRUE(x[i].x - lo_x >= gap && hi_x - x[i].x >= gap && x[i].y - lo_y >= gap && hi_y - x[i].y >= gap);
      c.walls[0] += x[i].x - lo_x == gap, c.walls[1] += hi_x - x[i].x == gap;
      c.walls[2] += x[i].y - lo_y == gap, c.walls[3] += hi_y - x[i].y == gap;
    }
  }
  return c;
}
}  // namespace

TEST(Lattice2d, PackingCountsAgreeWithTheirPositions) {
  const mpq_class a(107, 100000), d(1, 1000000);
  for (const Lattice L : all_lattices)
    for (int n = 1; n <= 5; ++n)
      for (int p = 1; p <= 6; ++p) {
        const Packing w = wall_packing(L, {n, p}, a, d);
        const BruteCounts bw = brute_force(w, a, d);
        EXPECT_EQ(w.pair_contacts, bw.pairs) << name(L) << " walls n=" << n << " p=" << p;
        EXPECT_EQ(w.wall_contacts, bw.walls) << name(L) << " walls n=" << n << " p=" << p;
        EXPECT_EQ(w.disks, n * p);
        const bool periodic_ok = n >= 3 && (L == Lattice::hex2d ? p >= 4 && p % 2 == 0 : p >= 3);
        if (!periodic_ok) {
          EXPECT_THROW(periodic_packing(L, {n, p}, a, d), std::invalid_argument) << name(L) << " n=" << n << " p=" << p;
          continue;
        }
        const Packing per = periodic_packing(L, {n, p}, a, d);
        EXPECT_EQ(per.pair_contacts, brute_force(per, a, d).pairs) << name(L) << " periodic n=" << n << " p=" << p;
        // the periodic packing is the lattice: its energy density and area fraction are the lattice's
        const Q23 l(mpq_class(2 * a - d));
        EXPECT_EQ(per.energy_density_coefficient * l * l, energy_density(L).coefficient);
        EXPECT_EQ(per.area_fraction.coefficient, lattice_area_fraction(L, a, d).coefficient);
      }
}

TEST(Lattice2d, WallPackingOfTheInterfaces) {
  // hex2d n = 5, p = 4 between walls: 4 rows of 4 + 3 row pairs of 9 contacts, 2 + 2 + 5 + 5 at the walls
  const mpq_class a(1, 2), d(0);
  const Packing w = wall_packing(Lattice::hex2d, {5, 4}, a, d);
  EXPECT_EQ(w.pair_contacts, 43);
  EXPECT_EQ(w.wall_contacts, (std::array<long long, 4>{2, 2, 5, 5}));
  EXPECT_EQ(w.box[0], Q23::rational(11, 2));  // (n - 1/2) l + 2 (a - delta), l = 1
  EXPECT_EQ(w.box[1], Q23(3) * r3 / Q23(2) + Q23(1));
  EXPECT_EQ(w.energy_density_coefficient, Q23::rational(57, 2) / w.area);
}

TEST(Lattice2d, BadInputIsAClearError) {
  const mpq_class a(1, 2);
  EXPECT_THROW(periodic_packing(Lattice::hex2d, {4, 5}, a, 0), std::invalid_argument);  // odd p
  EXPECT_THROW(periodic_packing(Lattice::hex2d, {4, 2}, a, 0), std::invalid_argument);  // touches twice
  EXPECT_THROW(periodic_packing(Lattice::square2d, {2, 4}, a, 0), std::invalid_argument);
  EXPECT_THROW(wall_packing(Lattice::hex2d, {0, 3}, a, 0), std::invalid_argument);
  EXPECT_THROW(wall_packing(Lattice::hex2d, {3, 3}, mpq_class(-1), 0), std::invalid_argument);
  EXPECT_THROW(wall_packing(Lattice::hex2d, {3, 3}, a, mpq_class(-1, 10)), std::invalid_argument);
  // square2d: the diagonal sqrt2 (1 - delta) touches when delta > 1 - 1/sqrt2 = 0.29 (a = 1/2)
  EXPECT_NO_THROW(wall_packing(Lattice::square2d, {3, 3}, a, mpq_class(29, 100)));
  EXPECT_THROW(wall_packing(Lattice::square2d, {3, 3}, a, mpq_class(30, 100)), std::invalid_argument);
  // hex2d: sqrt3 (1 - delta) > 1 until delta = 1 - 1/sqrt3 = 0.42
  EXPECT_NO_THROW(lattice_area_fraction(Lattice::hex2d, a, mpq_class(42, 100)));
  EXPECT_THROW(lattice_area_fraction(Lattice::hex2d, a, mpq_class(43, 100)), std::invalid_argument);
  EXPECT_THROW(parse_lattice("hex"), std::invalid_argument);
  try {
    periodic_packing(Lattice::hex2d, {4, 5}, a, 0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("p=5"), std::string::npos) << e.what();
  }
}

TEST(Lattice2d, DelaunayTrianglesAreEmptyAndTileTheCell) {
  for (const Lattice L : all_lattices)
    for (const Diagonal dg : {Diagonal::ne, Diagonal::nw}) {
      Q23 area(0);
      for (const Triangle& t : cell_triangles(L, dg)) {
        area += t.area;
        const V2 c = circumcentre(t);
        const Q23 r2 = norm2(t.node[0] - c);
        for (const V2& s : patch(L, 3)) EXPECT_TRUE(norm2(s - c) >= r2) << "a site inside a circumcircle";
        V2 sum_b;
        for (const V2& b : t.b) sum_b += b;
        EXPECT_EQ(sum_b, (V2{Q23(0), Q23(0)})) << "a closed triangle";
        for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(t.a[k] * Q23(-2), t.b[k]);  // eq. (16)
      }
      EXPECT_EQ(area, cell_area(L));
    }
}

TEST(Lattice2d, BagiAndSatakeVectors) {
  for (const Lattice L : all_lattices)
    for (const Diagonal dg : {Diagonal::ne, Diagonal::nw}) {
      const CellIdentities id = cell_identities(L, dg);
      const M2 AI = identity_times(cell_area(L));
      EXPECT_EQ(id.bagi_sum_l_outer_d, AI) << name(L) << " " << name(dg);  // eq. (21) exact for affine fields
      EXPECT_EQ(id.satake_sum_l_outer_h, AI);
      EXPECT_EQ(id.satake_sum_contact_areas, cell_area(L));
      EXPECT_EQ(id.triangle_area_sum, cell_area(L));
      const auto edges = edge_vectors(L, dg);
      for (const EdgeVectors& e : edges) {
        const auto opposite = std::find_if(edges.begin(), edges.end(), [&](const EdgeVectors& o) { return o.branch == -e.branch; });
        ASSERT_NE(opposite, edges.end());
        EXPECT_EQ(opposite->complementary, -e.complementary) << "d^{1j} of the edge to -l is d^{j1} = -d^{1j}";
        EXPECT_EQ(cross(e.branch, e.dual), Q23(0)) << "h is along n";
      }
    }
  // hex2d: d^{1j} = (sqrt3/3)(x_1 - x_j) and h = (sqrt3/3) n: both the Voronoi edge length l/sqrt3 long
  for (const EdgeVectors& e : edge_vectors(Lattice::hex2d)) {
    EXPECT_TRUE(e.contact);
    EXPECT_EQ(e.complementary, -e.branch * (r3 / Q23(3)));
    EXPECT_EQ(e.dual, e.branch * (r3 / Q23(3)));
  }
  EXPECT_EQ(edge_vectors(Lattice::hex2d).size(), 6u);
  // square2d: the two diagonal Delaunay edges are not contacts and their Voronoi edge is a point
  const auto sq = edge_vectors(Lattice::square2d, Diagonal::ne);
  ASSERT_EQ(sq.size(), 6u);
  EXPECT_FALSE(sq[4].contact);
  EXPECT_EQ(sq[4].branch, (V2{Q23(1), Q23(1)}));
  EXPECT_EQ(sq[4].dual_length, Q23(0));
  EXPECT_EQ(sq[4].complementary, (V2{Q23::rational(-1, 3), Q23::rational(-1, 3)}));
  // the subdivision changes the single vectors, not their sum (checked above)
  EXPECT_NE(edge_vectors(Lattice::square2d, Diagonal::nw)[0].complementary, sq[0].complementary);
}

TEST(Lattice2d, Documents) {
  const auto doc = theory::lattice2d_document(Lattice::hex2d);
  EXPECT_EQ(doc.at("energy_density_coefficient").at("exact"), "sqrt(3)");
  EXPECT_EQ(doc.at("emt_affine_voigt").at(0).at(0).at("exact"), "3*sqrt(3)/4");
  EXPECT_EQ(doc.at("emt_isotropy").at("c11_over_c12").at("exact"), "3");
  EXPECT_EQ(doc.at("coordination_number"), 6);
  EXPECT_EQ(doc.at("area_fraction").at("exact"), "pi*sqrt(3)/6");
  EXPECT_FALSE(doc.contains("delaunay_nw"));
  EXPECT_TRUE(theory::lattice2d_document(Lattice::square2d).contains("delaunay_nw"));
  const auto p = theory::packing2d_document(Lattice::hex2d, {5, 4}, false, theory::thesis_parameters());
  EXPECT_EQ(p.at("N"), 20);
  EXPECT_EQ(p.at("pair_contacts"), 43);
  EXPECT_EQ(p.at("wall_contacts").at("x+"), 2);
  const auto q = theory::packing2d_document(Lattice::hex2d, {5, 4}, true, theory::thesis_parameters());
  EXPECT_FALSE(q.contains("wall_contacts"));
  EXPECT_EQ(q.at("pair_contacts"), 60);
}

TEST(Lattice2d, KruytRothenburgVectors) {
  for (const Lattice L : all_lattices) {
    EXPECT_EQ(kruyt_rothenburg_sum_l_outer_h(L), identity_times(cell_area(L))) << name(L);  // eq. (22) exact for affine fields
    for (const PolygonVectors& pv : kruyt_rothenburg_vectors(L)) {
      const std::size_t sides = L == Lattice::hex2d ? 3 : 4;  // triangles and squares of touching disks
      EXPECT_EQ(pv.left.size(), sides);
      EXPECT_EQ(pv.right.size(), sides);
      EXPECT_EQ(pv.left[0], (V2{Q23(0), Q23(0)}));
      EXPECT_EQ(pv.left[1], pv.branch);
      EXPECT_EQ(pv.right.back(), pv.branch);
      EXPECT_EQ(cross(pv.branch, pv.h), Q23(0)) << "h is along l on a lattice";
      EXPECT_TRUE(dot(pv.branch, pv.h) > Q23(0));
    }
  }
  // all polygons triangles (hex2d): Kruyt-Rothenburg is Bagi (sec. 2.2.2): h^{1j} = -d^{1j} (Bagi pairs u_1 - u_j)
  const auto kr = kruyt_rothenburg_vectors(Lattice::hex2d);
  const auto bagi = edge_vectors(Lattice::hex2d);
  for (std::size_t c = 0; c < kr.size(); ++c) EXPECT_EQ(kr[c].h, -bagi[c].complementary) << kr[c].label;
  // square2d: squares, not triangles: h = n (the whole side), Bagi's d of either subdivision differs
  const auto sq = kruyt_rothenburg_vectors(Lattice::square2d);
  EXPECT_EQ(sq[0].h, (V2{Q23(1), Q23(0)}));
  EXPECT_NE(sq[0].h, -edge_vectors(Lattice::square2d, Diagonal::ne)[0].complementary);
}
