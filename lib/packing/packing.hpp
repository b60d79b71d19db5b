// A lattice packing before any dynamics: integer sites in a LatticeFrame plus its boundary, free of
// the scalar type and of the physical radius/overlap (the engine embeds it: position = origin + l w X).
// Generators: hcp.hpp (the thesis' periodic and wall HCP), cubic.hpp (FCC and simple cubic).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lib/packing/lattice_frame.hpp"

namespace grainproof::packing {

// periodic: a box with minimum image; walls: six planar walls; open: nothing (free spheres, tests).
enum class BoundaryKind { periodic, walls, open };

// A planar wall normal to `axis`. side -1: the low wall (inward normal +e_axis), +1: the high wall.
// The wall touches the spheres whose site coordinate along `axis` equals `site_coordinate` with the
// packing's overlap delta: it lies a - delta beyond those sites (eqs. 131-140).
struct Wall {
  int axis = 0;
  int side = -1;
  std::int64_t site_coordinate = 0;
};

struct Packing {
  std::string lattice;  // "hcp", "fcc", "sc"
  BoundaryKind boundary = BoundaryKind::periodic;
  LatticeFrame frame;
  std::vector<Int3> sites;      // sites[i] is the thesis' sphere number i + 1
  std::vector<char> layer;      // 'A', 'B', 'C' for close-packed layers, 'S' for simple cubic
  Int3 box_units{};             // periodic: box edge k is box_units[k] * w_k * l
  std::array<Wall, 6> walls{};  // walls: x-, x+, y-, y+, z-, z+ (index = MercuryDPM wall index)
  // Site (0,0,0) lies at origin_a * a + origin_delta * delta on every axis from the low box face / low
  // walls: 1/2 a for the periodic HCP (eq. 120), a - delta for the wall HCP (eq. 131).
  double origin_a = 0.5;
  double origin_delta = 0.0;
  int n = 0, p = 0, q = 0;  // the generator's parameters

  std::size_t size() const { return sites.size(); }
};

// The exact squared site distance of spheres i and j (units of l^2) through the periodic image
// `image` (box vectors added to the j site).
Fraction site_distance2(const Packing& pk, std::size_t i, std::size_t j, const Int3& image = {0, 0, 0});

// Free spheres on given sites of `frame` with no boundary (boundary = open), e.g. a two-sphere collision.
Packing open_packing(const LatticeFrame& frame, std::vector<Int3> sites);

}  // namespace grainproof::packing
