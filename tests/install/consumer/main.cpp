// Prints the exact relaxed C11 of the HCP through the installed headers and library.
#include <iostream>

#include "theory/hcp/emt.hpp"

int main() {
  const auto el = grainproof::theory::hcp_elasticity();
  std::cout << el.relaxed(0, 0).str() << "\n";  // expected 29*sqrt(2)/24
  return el.relaxed(0, 0) == grainproof::exact::Q23::sqrt2() * grainproof::exact::Q23::rational(29, 24) ? 0 : 1;
}
