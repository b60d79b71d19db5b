#include "lib/validation/theory_lookup.hpp"

#include <cstddef>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "theory/exact/expr.hpp"
#include "theory/lattice2d/lattice2d.hpp"
#include "theory/output/document.hpp"
#include "theory/output/lattice2d_document.hpp"
#include "theory/output/packing_document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::validation {

// The exact theory for the run's radius and overlap (the quantities in units of l, k/l do not depend on
// k, density or dashpot; paths under thesis_parameters/ are the thesis' SI values and are refused). The 2D lattices'
// documents (theory/output/lattice2d_document.hpp) are the keys "hex2d" and "square2d": theory('hex2d/...'); a 2D
// packing of a given size is theory('packing2d/LATTICE:n,p:walls|periodic/...') (theory_decimal).
const nlohmann::json& theory_for(double radius, double overlap) {
  static std::map<std::pair<double, double>, nlohmann::json> cache;
  auto it = cache.find({radius, overlap});
  if (it != cache.end()) return it->second;
  theory::ThesisParameters p = theory::thesis_parameters();
  p.radius = mpq_class(radius);  // the scene's IEEE double, exactly
  p.overlap = mpq_class(overlap);
  nlohmann::json doc = theory::theory_document(p);
  for (const auto lattice : theory::lattice2d::all_lattices) {
    const std::string key(theory::lattice2d::name(lattice));
    if (doc.contains(key)) throw std::logic_error("theory_for: the HCP theory document already has a key '" + key + "'");
    doc[key] = theory::lattice2d_document(lattice, p);
  }
  return cache.emplace(std::pair{radius, overlap}, std::move(doc)).first->second;
}

namespace {
// theory('packing2d/SPEC/key...'): the 2D lattice packing SPEC = "LATTICE:n,p:walls|periodic"
// (theory::packing_document_of) for the document's radius and overlap, exact, cached per spec and document.
const nlohmann::json& packing2d_for(const nlohmann::json& doc, const std::string& spec, const std::string& path) {
  static std::map<std::pair<const nlohmann::json*, std::string>, nlohmann::json> cache;
  const auto key = std::pair{&doc, spec};
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  if (spec.find(':') == std::string::npos)
    throw std::invalid_argument("theory('" + path + "'): packing2d/ takes a 2D packing LATTICE:n,p:walls|periodic, not '" + spec + "'");
  const nlohmann::json* a = theory::resolve_path(doc, "hex2d/parameters/radius/exact");
  const nlohmann::json* d = theory::resolve_path(doc, "hex2d/parameters/overlap/exact");
  if (!a || !d || !a->is_string() || !d->is_string())
    throw std::invalid_argument("theory('" + path + "'): the theory document has no 2D parameters (use theory_for)");
  theory::ThesisParameters p = theory::thesis_parameters();
  p.radius = exact::Q23::parse(a->get<std::string>()).coeff(exact::Q23::one);
  p.overlap = exact::Q23::parse(d->get<std::string>()).coeff(exact::Q23::one);
  try {
    return cache.emplace(key, theory::packing_document_of(spec, p)).first->second;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("theory('" + path + "'): " + e.what());
  }
}
}  // namespace

std::string theory_decimal(const nlohmann::json& doc, const std::string& path) {
  if (path.rfind("thesis_parameters", 0) == 0)
    throw std::invalid_argument(
        "theory('" + path + "'): thesis_parameters/ holds the thesis' SI values; write the formula with the run variables k, delta, a, l");
  const nlohmann::json* node = nullptr;
  if (path.rfind("packing2d/", 0) == 0) {  // a 2D packing of a given size: theory('packing2d/hex2d:6,4:walls/N')
    const std::size_t start = std::string("packing2d/").size(), slash = path.find('/', start);
    if (slash == std::string::npos) throw std::invalid_argument("theory('" + path + "'): packing2d/SPEC/quantity needs a quantity");
    node = theory::resolve_path(packing2d_for(doc, path.substr(start, slash - start), path), path.substr(slash + 1));
  } else {
    node = theory::resolve_path(doc, path);
  }
  if (!node) throw std::invalid_argument("theory('" + path + "'): no such quantity in the theory document (theory/CONVENTIONS.md)");
  if (node->is_number()) return nlohmann::json(*node).dump();
  if (!node->is_object() || !node->contains("exact") || !(*node)["exact"].is_string())
    throw std::invalid_argument("theory('" + path + "'): not an exact number {exact, value, decimal}");
  return exact::parse_exact_expression((*node)["exact"].get<std::string>()).decimal(60);
}

// The thesis' printed value: the last entry with this quantity printed as a plain decimal (e.g. "43.35"
// rather than the quotient "6.48e-5/1.49e-6"), else the last one that evaluates.
// A printed matrix or vector is indexed by trailing path components: printed('sim/eq156/0/0').
std::string printed_decimal(const std::string& path) {
  std::string quantity = path;
  std::vector<std::size_t> index;  // trailing integer components, outermost first
  while (true) {
    const std::size_t slash = quantity.rfind('/');
    if (slash == std::string::npos || slash + 1 == quantity.size() ||
        quantity.find_first_not_of("0123456789", slash + 1) != std::string::npos || !theory::thesis_printed(quantity).empty())
      break;
    index.insert(index.begin(), static_cast<std::size_t>(std::stoul(quantity.substr(slash + 1))));
    quantity.erase(slash);
  }
  auto entries = theory::thesis_printed(quantity);
  if (entries.empty()) throw std::invalid_argument("printed('" + path + "'): verify/thesis-printed.json has no entry with this quantity");
  if (!index.empty()) {
    for (auto& e : entries) {
      for (const std::size_t i : index) {
        if (!e.is_array() || i >= e.size())
          throw std::invalid_argument("printed('" + path + "'): the printed value of '" + quantity + "' has no element " +
                                      std::to_string(i) + " there");
        nlohmann::json sub = e[i];
        e = std::move(sub);
      }
    }
  }
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string() && exact::is_decimal_literal(it->get<std::string>())) return it->get<std::string>();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string()) return exact::parse_exact_expression(it->get<std::string>()).decimal(40);
  throw std::invalid_argument("printed('" + path + "'): the printed value is not a number");
}

}  // namespace grainproof::validation
