// grainproof theory: the exact HCP theory as JSON, Markdown or LaTeX; the exact 2D lattices (hex2d, square2d) as JSON.
#include <charconv>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lib/cli/commands.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/report/theory_report.hpp"
#include "theory/output/document.hpp"
#include "theory/output/lattice2d_document.hpp"
#include "theory/output/packing_document.hpp"

namespace grainproof::cli {

namespace {
struct TheoryOptions {
  bool json = false;
  std::string md, tex;
  std::string packing;  // "n,p,q" (the HCP wall packing) or "LATTICE:n,p[:walls|:periodic]" (2D)
  std::string lattice;  // hex2d | square2d: the 2D theory document
};

// A comma-separated list of `count` positive integers (the sizes of --packing); throws std::invalid_argument naming
// the text and the rule.
std::vector<int> parse_sizes(std::string_view text, std::size_t count, const std::string& what, const std::string& spec) {
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    int v = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || v < 1)
      throw std::invalid_argument("--packing '" + spec + "': '" + std::string(part) + "' is not a positive integer (" + what + ")");
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() != count)
    throw std::invalid_argument("--packing '" + spec + "': " + std::to_string(out.size()) + " numbers, expected " + std::to_string(count) +
                                " (" + what + ")");
  return out;
}

// --packing n,p,q (3D HCP between walls, eqs. 138-141) or LATTICE:n,p[:walls|:periodic] (2D, walls by default).
nlohmann::json packing_json(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos) {
    const auto v = parse_sizes(spec, 3, "n,p,q of the HCP wall packing, or LATTICE:n,p for a 2D lattice", spec);
    return theory::packing_document(theory::PackingSize{v[0], v[1], v[2]}, theory::thesis_parameters());
  }
  const auto lattice = theory::lattice2d::parse_lattice(std::string_view(spec).substr(0, colon));
  std::string rest = spec.substr(colon + 1);
  bool periodic = false;
  if (const std::size_t c2 = rest.find(':'); c2 != std::string::npos) {
    const std::string boundary = rest.substr(c2 + 1);
    if (boundary != "walls" && boundary != "periodic")
      throw std::invalid_argument("--packing '" + spec + "': boundary '" + boundary + "' is not walls or periodic");
    periodic = boundary == "periodic";
    rest.erase(c2);
  }
  const auto v = parse_sizes(rest, 2, "n,p of the 2D lattice: n disks a row, p rows", spec);
  return theory::packing2d_document(lattice, theory::lattice2d::PackingSize{v[0], v[1]}, periodic, theory::thesis_parameters());
}

// The report file, written atomically (lib/io/atomic_file.hpp); a failure is bad usage (exit 2).
int write_file(const std::string& path, const std::string& text) {
  try {
    io::write_file_atomically(path, text);
  } catch (const std::exception& e) {
    std::cerr << "grainproof theory: " << e.what() << "\n";
    return exit_usage;
  }
  return exit_ok;
}
}  // namespace

void register_theory(CLI::App& app) {
  auto opts = std::make_shared<TheoryOptions>();
  auto* cmd =
      app.add_subcommand("theory", "Exact HCP theory of the thesis (chapter 3, sec. 5.3) and of the 2D lattices in Q(sqrt2, sqrt3)");
  cmd->add_flag("--json", opts->json, "print every quantity as one JSON object on stdout");
  cmd->add_option("--md", opts->md, "write the theory report as Markdown to this file (e.g. reports/theory.md)");
  cmd->add_option("--tex", opts->tex, "write the theory report as LaTeX to this file (e.g. reports/theory.tex)");
  cmd->add_option("--packing", opts->packing,
                  "with --json: only the packing of this size: n,p,q the HCP wall packing (N eq. 141, walls eqs. 138-140, wall "
                  "contacts, t_c eq. 117); hex2d:n,p or square2d:n,p[:walls|:periodic] a 2D lattice packing (N, contacts, box, "
                  "area fraction, energy density)");
  cmd->add_option("--lattice", opts->lattice,
                  "with --json: the exact theory of a 2D lattice of equal disks, hex2d or square2d (normals, fabric, EMT, "
                  "energy density, area fraction, Bagi and Satake vectors)");
  cmd->callback([opts] {
    if (!opts->packing.empty() || !opts->lattice.empty()) {
      const char* what = !opts->packing.empty() ? "--packing" : "--lattice";
      if (!opts->json || !opts->md.empty() || !opts->tex.empty() || (!opts->packing.empty() && !opts->lattice.empty())) {
        std::cerr << "grainproof theory: " << what << " goes with --json alone\n";
        set_exit_code(exit_usage);
        return;
      }
      try {
        const auto doc = !opts->packing.empty() ? packing_json(opts->packing)
                                                : theory::lattice2d_document(theory::lattice2d::parse_lattice(opts->lattice));
        std::cout << doc.dump(1) << "\n";
        set_exit_code(exit_ok);
      } catch (const std::invalid_argument& e) {
        std::cerr << "grainproof theory " << what << ": " << e.what() << "\n";
        set_exit_code(exit_usage);
      }
      return;
    }
    if (!opts->json && opts->md.empty() && opts->tex.empty()) {
      std::cerr << "grainproof theory: nothing to do: give --json, --md FILE or --tex FILE\n";
      set_exit_code(exit_usage);
      return;
    }
    const auto doc = theory::theory_document();
    int code = exit_ok;
    if (opts->json) std::cout << doc.dump(1) << "\n";
    if (!opts->md.empty()) code = std::max(code, write_file(opts->md, report::theory_markdown(doc)));
    if (!opts->tex.empty()) code = std::max(code, write_file(opts->tex, report::theory_latex(doc)));
    set_exit_code(code);
  });
}

}  // namespace grainproof::cli
