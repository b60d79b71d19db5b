// Volume and mass of one sphere (3D) or disk (2D), the one place these are written.
#pragma once

#include <cstddef>

#include "lib/math/scalar.hpp"

namespace grainproof::physics {

// V = (4/3) pi r^3
template <class T>
T sphere_volume(const T& r) {
  return T(4) / T(3) * math::pi<T>() * r * r * r;
}

// m = rho (4/3) pi r^3 (sec. 4.1: density rho, radius a). Evaluated left to right as rho 4 / 3 pi r r r, the
// order the DEM engine has always used (its trajectories stay bit-identical); it may differ from
// rho * sphere_volume(r) in the last bit.
template <class T>
T sphere_mass(const T& density, const T& r) {
  return density * T(4) / T(3) * math::pi<T>() * r * r * r;
}

// A = pi r^2: the area of a disk (2D)
template <class T>
T disk_area(const T& r) {
  return math::pi<T>() * r * r;
}

// m = rho pi r^2: a disk (2D) with rho per unit area (= a disk of unit thickness), the 2D mass convention.
template <class T>
T disk_mass(const T& density, const T& r) {
  return density * math::pi<T>() * r * r;
}

// Sum of the sphere volumes over the box volume, as the thesis' ene files report it (overlaps not subtracted):
// N (4/3) pi a^3 / V (eqs. 131/142). Evaluated left to right as N 4 / 3 pi a a a / V, the order summary.json and
// the validation cases have always used (their printed fractions stay bit-identical).
template <class T>
T solid_fraction_of_equal_spheres(std::size_t count, const T& r, const T& volume) {
  return T(static_cast<double>(count)) * T(4) / T(3) * math::pi<T>() * r * r * r / volume;
}

}  // namespace grainproof::physics
