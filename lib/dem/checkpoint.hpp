// The engine's checkpoint: the complete dynamic state including the neighbour list, bit-exact (the scalar
// encoding is serialize.hpp), so that a run restarted from it continues bit-for-bit as the uninterrupted
// one (same binary, same spec). Format "GPCKPT02": precision, N, step, then the parts' state in a fixed order.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/neighbor_list.hpp"
#include "lib/math/scalar.hpp"
#include "lib/dem/serialize.hpp"
#include "lib/dem/state.hpp"

namespace grainproof::dem {

template <class T>
void save_checkpoint(std::ostream& os, const DynamicState<T>& s, const NeighborList<T>& nl, const Boundaries<T>& bd) {
  using namespace serialize;
  const char magic[8] = {'G', 'P', 'C', 'K', 'P', 'T', '0', '2'};
  os.write(magic, 8);
  write_pod(os, static_cast<std::int32_t>(math::ScalarTraits<T>::precision));
  write_pod(os, static_cast<std::uint64_t>(s.n));
  write_pod(os, s.step);
  auto vec = [&](const std::vector<T>& x) {
    write_pod(os, static_cast<std::uint64_t>(x.size()));
    for (const auto& e : x) write_scalar(os, e);
  };
  vec(s.d);
  vec(s.v);
  vec(s.f);
  vec(s.vp);
  for (const auto& e : nl.d_build) write_pod(os, e);
  for (std::size_t k = 0; k < 3; ++k) write_scalar(os, bd.dL[k]), write_pod(os, nl.dL_build[k]);
  for (std::size_t w = 0; w < 6; ++w) {
    write_scalar(os, bd.wall_u[w]);
    write_scalar(os, bd.wall_v[w]);
    write_pod(os, nl.wall_u_build[w]);
    for (std::size_t k = 0; k < 3; ++k) write_scalar(os, bd.wall_force[w][k]);
  }
  write_pod(os, static_cast<std::uint64_t>(nl.pairs.size()));
  for (const auto& p : nl.pairs) write_pod(os, p);
  write_pod(os, static_cast<std::uint64_t>(nl.kinds_base.size()));
  for (const auto& k : nl.kinds_base) {
    for (std::size_t c = 0; c < 3; ++c) write_scalar(os, k.s[c]);
    write_scalar(os, k.c0);
    write_scalar(os, k.l2q);
    for (std::size_t c = 0; c < 3; ++c) write_pod(os, k.image[c]);
  }
  write_pod(os, static_cast<std::uint8_t>(bd.deforming));
  write_pod(os, static_cast<std::uint64_t>(nl.wall_candidates.size()));
  for (const auto& w : nl.wall_candidates) {
    write_pod(os, w.i);
    write_pod(os, w.wall);
    write_scalar(os, w.c0);
  }
  write_pod(os, nl.max_disp);
  write_pod(os, s.energy_bound);
  write_pod(os, nl.stats);
}

// Reads what save_checkpoint wrote into parts set up for the same scene (s.n spheres, d_build of size 3N),
// refusing another precision or sphere count; the derived tables (rows, kinds of the current box) are rebuilt.
template <class T>
void load_checkpoint(std::istream& is, DynamicState<T>& s, NeighborList<T>& nl, Boundaries<T>& bd) {
  using namespace serialize;
  char magic[8];
  is.read(magic, 8);
  if (!is || std::string(magic, 8) != "GPCKPT02") throw std::runtime_error("checkpoint: not a grainproof checkpoint");
  std::int32_t prec = 0;
  std::uint64_t n = 0;
  read_pod(is, prec);
  read_pod(is, n);
  if (prec != static_cast<std::int32_t>(math::ScalarTraits<T>::precision))
    throw std::runtime_error("checkpoint: written in precision " + std::string(math::precision_name(static_cast<math::Precision>(prec))) +
                             ", the scene asks for " + math::precision_name(math::ScalarTraits<T>::precision));
  if (n != s.n) throw std::runtime_error("checkpoint: " + std::to_string(n) + " spheres, the scene has " + std::to_string(s.n));
  read_pod(is, s.step);
  auto vec = [&](std::vector<T>& x) {
    std::uint64_t sz = 0;
    read_pod(is, sz);
    x.resize(sz);
    for (auto& e : x) read_scalar(is, e);
  };
  vec(s.d);
  vec(s.v);
  vec(s.f);
  vec(s.vp);
  for (auto& e : nl.d_build) read_pod(is, e);
  for (std::size_t k = 0; k < 3; ++k) read_scalar(is, bd.dL[k]), read_pod(is, nl.dL_build[k]);
  for (std::size_t w = 0; w < 6; ++w) {
    read_scalar(is, bd.wall_u[w]);
    read_scalar(is, bd.wall_v[w]);
    read_pod(is, nl.wall_u_build[w]);
    for (std::size_t k = 0; k < 3; ++k) read_scalar(is, bd.wall_force[w][k]);
  }
  std::uint64_t sz = 0;
  read_pod(is, sz);
  nl.pairs.resize(sz);
  for (auto& p : nl.pairs) read_pod(is, p);
  read_pod(is, sz);
  nl.kinds_base.resize(sz);
  for (auto& k : nl.kinds_base) {
    for (std::size_t c = 0; c < 3; ++c) read_scalar(is, k.s[c]);
    read_scalar(is, k.c0);
    read_scalar(is, k.l2q);
    for (std::size_t c = 0; c < 3; ++c) read_pod(is, k.image[c]);
  }
  std::uint8_t deforming = 0;
  read_pod(is, deforming);
  bd.deforming = deforming != 0;
  read_pod(is, sz);
  nl.wall_candidates.resize(sz);
  for (auto& w : nl.wall_candidates) {
    read_pod(is, w.i);
    read_pod(is, w.wall);
    read_scalar(is, w.c0);
  }
  read_pod(is, nl.max_disp);
  read_pod(is, s.energy_bound);
  read_pod(is, nl.stats);
  if (!is) throw std::runtime_error("checkpoint: truncated file");
  nl.index_rows(s.n);
  nl.refresh_kinds(bd);
}

}  // namespace grainproof::dem
