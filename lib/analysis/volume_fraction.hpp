// The volume fraction of any axis-aligned box of a packing (issue 4, item 5), the thesis' center sub-cell
// of a d-cut division (Table 14, "divisions 0..8") and its moving-average method (sec. 4.4.2, Fig. 25,
// Table 7), from the exact part of every sphere inside the box (sphere_box_volume.hpp), not the thesis'
// branch-vector slicing.
//
// What is computed, exactly:
//   solid  = sum over spheres, and for a periodic set over all their periodic images, of |B_i n box|;
//   lenses = sum over overlapping pairs (images included) of |B_i n B_j n box|            (only if asked);
//   fraction = (solid - lenses) / |box|.
// Without the lens correction the fraction is the integral of the number of spheres covering a point, so
// it exceeds the true solid fraction (and can exceed 1) only where spheres overlap, by lenses / |box|
// (about 6 x 3/8 (delta/a)^2 = 2.3e-6 relative for the thesis' HCP at delta/a = 1e-3). With it, the
// Bonferroni inequality 1[union] >= sum 1[B_i] - sum_{i<j} 1[B_i n B_j] makes the result a lower bound of
// the union's fraction, so <= 1, and exact wherever no point lies in three spheres (equal spheres of a
// lattice with delta < (2 - sqrt3) a); the result is clamped to [0, 1] against round-off only.
//
// Accuracy (double): each cut sphere is evaluated with an absolute tolerance rel_tol |box| / (2 n_cut),
// escalating its precision when needed (sphere_box_volume below), so the spheres contribute at most
// rel_tol/2 to the fraction's error; each lens cut by the box to rel_tol |box| / (2 n_lenses) by its
// quadrature estimate; error_bound adds these, the round-off of the whole spheres and of the sums. Image positions are formed in T (p + m
// L): a perturbation of a center by u |p + m L|.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/analysis/sphere_box_volume.hpp"

namespace grainproof::analysis {

// |sphere n box| to a requested accuracy: the closed form in T, then, while its error bound exceeds
// max(rel_tol V, abs_tol), the same closed form in float128 and then in MPFR with 100 digits from the
// exactly converted inputs. Instantiated for double, boost float128 and mpfr_float_50 (volume_fraction.cpp).
// The returned bound meets the tolerance unless V < ~1e-80 r^3 (then it is the 100-digit bound).
template <class T>
VolumeBound<T> sphere_box_volume(const math::Vec3<T>& center, const T& radius, const AlignedBox<T>& box, const T& rel_tol = T(1e-13),
                                 const T& abs_tol = T(0));

struct VolumeFractionOptions {
  bool subtract_lenses = false;  // subtract |B_i n B_j n box| for every overlapping pair
  // Target for the error of the fraction (absolute): rel_tol/2 for the sphere parts (a bound), rel_tol/2 for the
  // lens parts (Gauss-Kronrod estimates), shared equally among the cut spheres and among the lenses.
  double rel_tol = 1e-13;
};

template <class T>
struct VolumeFraction {
  AlignedBox<T> box;
  T box_volume{0};
  T solid_volume{0};       // sum of |B_i n box|
  T lens_volume{0};        // sum of |B_i n B_j n box| subtracted (0 unless subtract_lenses)
  T fraction{0};           // (solid - lens) / box volume
  T spheres{0};            // sum of |B_i n box| / |B_i|: the number of spheres in the box (Table 14's N)
  T error_bound{0};        // on `fraction`
  std::size_t whole = 0;   // sphere images wholly inside the box
  std::size_t cut = 0;     // sphere images cut by the box's faces
  std::size_t lenses = 0;  // lenses with a part inside the box
};

// Throws std::invalid_argument for an invalid point set (PointSet::validate) or a box with low > high or a
// zero width (its volume fraction is undefined), naming the axis, the values and the rule.
template <class T>
VolumeFraction<T> volume_fraction(const core::PointSet<T>& ps, const AlignedBox<T>& box, const VolumeFractionOptions& options = {});

// The packing's box: periodic and walls [box_low, box_low + box_length]; an open set has none (throws).
template <class T>
AlignedBox<T> packing_box(const core::PointSet<T>& ps);

// Center sub-cell of the division of `whole` by d cuts per axis into m = d + 1 cells per axis (Table 14:
// d = 0 is the whole box, d = 2 the center of 3 x 3 x 3). The cell has the grid's edge L/m. For odd m it is
// the middle grid cell; for even m (odd d) there is no middle grid cell and
//   centered: the cell of edge L/m centered on the box center, [low + L (m-1)/(2m), low + L (m+1)/(2m)]
//            (straddling the 2 x 2 x 2 middle grid cells; the same formula as for odd m), or
//   upper:   the grid cell just above the center, [low + L/2, low + L/2 + L/m].
enum class EvenCenter { centered, upper };
template <class T>
AlignedBox<T> center_cell(const AlignedBox<T>& whole, int divisions, EvenCenter rule = EvenCenter::centered);

// The moving average of sec. 4.4.2 / Fig. 25 / Table 7. Reading of Fig. 25 ("shifted from the
// bottom-left-front part (the red box) to the top-right-back part (blue box) of the packing in e.g. ten
// steps"): the cell has the grid's edge L/m (m = divisions + 1 = 3 in the thesis) and slides along the
// chosen direction from the first grid cell to the last in K - 1 equal steps of L (m - 1) / (m (K - 1)):
//   sample s = 0..K-1, on every shifted axis: low_s = low + L (m - 1) s / (m (K - 1)), high_s = low_s + L/m;
// on an axis that is not shifted the cell stays the center cell. So sample 0 is the bottom-left-front grid
// cell (for x: the left cell of the middle row), sample K-1 the top-right-back one, and for odd K the middle
// sample is the center cell itself for every direction (Table 7's shift 6 of 11 is the same 0.761 in all four
// columns, which supports this reading). K = 1 is the center cell alone. Table 7's end samples (0.758, 0.742
// diagonally) show no wall effect, unlike the corner cells (0.64, 0.60 here for its 1584-sphere packing): the
// thesis may have moved the cell less far; `reach` sets the end samples' distance from the center cell in cell
// edges (default (m - 1)/2 = 1: the corner cells), low_s = center low + (2 s / (K - 1) - 1) reach L/m.
enum class ShiftDirection { x, y, z, diagonal };
ShiftDirection parse_shift_direction(const std::string& text);  // "x", "y", "z", "diagonal"; throws otherwise
const char* shift_direction_name(ShiftDirection d);

struct MovingAverageOptions {
  ShiftDirection direction = ShiftDirection::diagonal;
  int samples = 11;   // K (Table 7)
  int divisions = 2;  // cuts per axis (3 x 3 x 3 in the thesis)
  double reach = -1;  // end samples' offset from the center cell, in cell edges; < 0: (m - 1)/2 (grid end cells)
  VolumeFractionOptions fraction;
};

template <class T>
struct MovingAverage {
  std::vector<VolumeFraction<T>> samples;  // in shift order, each with its cell
  T average{0};                            // mean of the samples' fractions
  T error_bound{0};                        // mean of their error bounds
};

// The cell of sample s (validates the options: samples >= 1, divisions >= 0, 0 <= s < samples).
template <class T>
AlignedBox<T> moving_average_cell(const AlignedBox<T>& whole, const MovingAverageOptions& options, int sample);

template <class T>
MovingAverage<T> moving_average(const core::PointSet<T>& ps, const AlignedBox<T>& whole, const MovingAverageOptions& options = {});
template <class T>
MovingAverage<T> moving_average(const core::PointSet<T>& ps, const MovingAverageOptions& options = {}) {
  return moving_average(ps, packing_box(ps), options);
}

}  // namespace grainproof::analysis
