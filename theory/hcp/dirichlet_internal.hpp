// Helpers shared by the translation units of dirichlet.hpp (dirichlet.cpp, dirichlet_delaunay.cpp); not public.
#pragma once

#include <string>

#include "theory/hcp/dirichlet.hpp"

namespace grainproof::theory::dirichlet_internal {

Q23 det3(const V3& a, const V3& b, const V3& c);
std::string str(const V3& v);
bool is_zero(const V3& v);

}  // namespace grainproof::theory::dirichlet_internal
