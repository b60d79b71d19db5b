// Per-particle strain: a displacement gradient and its symmetric part for every sphere, from one Delaunay
// tessellation of the reference snapshot (the space cells of Bagi, lib/analysis/bagi.hpp). Two definitions:
//
//  bagi      the volume-weighted mean of the gradients of the Delaunay cells incident to the sphere, each
//            cell's gradient being eq. (14) on that cell alone (e^c V^c = sum_k u^k (x) a^k = -(1/3) sum_k
//            (u^k - u^0) (x) b^k, eqs. 15-17):
//              e_p = sum_c m_pc V^c e^c / sum_c m_pc V^c,   V_p = (1/4) sum_c m_pc V^c  (tributary volume),
//            m_pc = the number of nodes of cell c that are sphere p (1 or 0, except a periodic box so small
//            that a cell holds two images of one sphere). Identity (sum_p m_pc = 4 for every cell):
//              sum_p V_p e_p = (1/4) sum_c (sum_p m_pc) V^c e^c = sum_c V^c e^c = V e_Bagi     (eq. 21),
//            exact in exact arithmetic; tests/analysis/particle_strain_test.cpp checks it to round-off.
//  bestfit  the local least-squares gradient over the sphere's Delaunay neighbours (the ends of the
//            tessellation edges at p): minimise sum_j |Delta u_pj - L l_pj|^2, so
//              L_p = (sum_j Delta u_pj (x) l_pj) (sum_j l_pj (x) l_pj)^-1,
//            which is Cambou's eq. (41) (thesis sec. 2.3.2, the best-fit over Delaunay edges) restricted to
//            the edges at one sphere -- the per-atom deformation gradient of Zimmerman et al. (2009) and of
//            Falk & Langer's D2_min fit (1998), with the Delaunay neighbours as the neighbour set.
//            Why Delaunay neighbours rather than contacts: the set needs no cut-off, survives the loss of
//            contacts in tension, is the one tessellation that `bagi` uses (the reference is tessellated
//            once for both), and for a sphere of any non-flat cell it spans 3D.
//            Not computable: when the neighbours do not span 3D, i.e. det F <= sqrt(eps) (tr F / 3)^3
//            (F = sum l (x) l; then cond F > 27 / sqrt(eps), so half the digits or more would be lost), or
//            when the sphere has no used edge at all. Such a sphere has valid = 0 and a zero gradient;
//            writers must carry the flag (never a NaN).
// The two differ on non-affine fields. Example: the internal relaxation of an HCP under uniaxial load, a shift
// of the B layers against the A layers, is invisible to the per-sphere bagi mean in the perfect HCP (observed
// to round-off, tests/analysis/particle_strain_test.cpp) but not to bestfit, whose Delaunay neighbours are
// unbalanced between the sublattices once the octahedra are split (~0.3 sigma/l for a shift sigma). From a
// perturbed (e.g. relaxed) reference the octahedra split differently and bagi sees the shift per sphere too
// (~0.016 |eps| in tests/io/vtk_strain_test.cpp); the volume-weighted mean is the box strain either way.
//
// Conventions as in bagi.hpp: e_ij = du_i/dx_j; a tessellation edge runs from sphere m to sphere n with
// l = x_n + r (x) L - x_m and Delta u = u(n, r) - u_m; periodic packings through the same images (and the
// same box gradient, tessellation::Displacement) as the global strains, so an affine field u = E x gives E
// at every sphere. Selection (bagi.hpp): only the used cells (all 4 spheres selected) and their edges enter;
// a sphere of no used cell is not computable for either definition.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lib/analysis/bagi.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/cell_geometry.hpp"

namespace grainproof::analysis {

template <class T>
struct ParticleStrains {
  std::string name;                      // "bagi" or "bestfit"
  std::vector<math::Mat3<T>> gradient;   // per sphere, e_ij = du_i/dx_j; zero where !valid
  std::vector<math::Mat3<T>> symmetric;  // (e + e^T) / 2: the strain
  std::vector<char> valid;               // 1: computed; 0: not computable (see above)
  std::vector<std::size_t> n_used;       // bagi: incident used cells (with multiplicity m_pc); bestfit: neighbours
  std::size_t valid_count() const {
    std::size_t n = 0;
    for (char v : valid) n += v != 0;
    return n;
  }
};

// The least-squares gradient L = D F^-1 of one sphere (F = sum l (x) l, D = sum Delta u (x) l), or false when
// F does not span 3D: det F <= sqrt(eps) (tr F / 3)^3 (see above). Exposed for the rank test.
template <class T>
bool local_bestfit(const math::Mat3<T>& F, const math::Mat3<T>& D, math::Mat3<T>& L);

template <class T>
class ParticleStrainSystem {
 public:
  // Tessellates the reference snapshot once (what BagiSystem throws).
  explicit ParticleStrainSystem(const core::PointSet<T>& reference, const core::Selection& selection = {},
                                const tessellation::Options& options = {});

  const BagiSystem<T>& bagi() const { return bagi_; }
  std::size_t size() const { return tributary_.size(); }
  const std::vector<T>& tributary_volume() const { return tributary_; }  // V_p = (1/4) sum_c m_pc V^c

  ParticleStrains<T> bagi_strain(const tessellation::Displacement<T>& u) const;     // eq. (14) per cell, mean per sphere
  ParticleStrains<T> bestfit_strain(const tessellation::Displacement<T>& u) const;  // eq. (41) per sphere

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return bagi_.affine(E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const { return bagi_.displacement_to(current); }

 private:
  void check(const tessellation::Displacement<T>& u) const;
  tessellation::CellGeometry<T> geometry(std::size_t cell) const;  // eqs. (15)-(16) of one cell

  BagiSystem<T> bagi_;
  std::vector<T> tributary_;
  std::vector<math::Mat3<T>> lxl_;     // per sphere: F = sum over its edges of l (x) l (reference geometry)
  std::vector<std::size_t> edges_at_;  // per sphere: number of edges (neighbours) at it
};

extern template bool local_bestfit<double>(const math::Mat3<double>&, const math::Mat3<double>&, math::Mat3<double>&);
extern template bool local_bestfit<math::quad>(const math::Mat3<math::quad>&, const math::Mat3<math::quad>&, math::Mat3<math::quad>&);
extern template bool local_bestfit<math::mpfr50>(const math::Mat3<math::mpfr50>&, const math::Mat3<math::mpfr50>&,
                                                 math::Mat3<math::mpfr50>&);
extern template class ParticleStrainSystem<double>;
extern template class ParticleStrainSystem<math::quad>;
extern template class ParticleStrainSystem<math::mpfr50>;

}  // namespace grainproof::analysis
