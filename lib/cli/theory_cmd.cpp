// grainproof theory: the exact HCP theory as JSON, Markdown or LaTeX; the exact 2D lattices (hex2d, square2d) as JSON.
#include <iostream>
#include <stdexcept>
#include <string>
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
                  "energy density, area fraction, Bagi, Satake and Kruyt-Rothenburg vectors)");
  cmd->callback([opts] {
    if (!opts->packing.empty() || !opts->lattice.empty()) {
      const char* what = !opts->packing.empty() ? "--packing" : "--lattice";
      if (!opts->json || !opts->md.empty() || !opts->tex.empty() || (!opts->packing.empty() && !opts->lattice.empty())) {
        std::cerr << "grainproof theory: " << what << " goes with --json alone\n";
        set_exit_code(exit_usage);
        return;
      }
      try {
        const auto doc = !opts->packing.empty() ? theory::packing_document_of(opts->packing, theory::thesis_parameters())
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
