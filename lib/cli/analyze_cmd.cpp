// grainproof analyze --ref A --cur B [...]: the micromechanics of chapter 2 over all spheres of a snapshot pair.
// Parses the options into a request, calls sim::analyze_files (read, lib/analysis/pipeline.hpp, explain), prints.
// Snapshot names: lib/io/snapshot_reader.hpp.
#include <fmt/format.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lib/cli/commands.hpp"
#include "lib/explain/explain.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/sim/analyze_files.hpp"

namespace grainproof::cli {

namespace {

using analysis::ExplainKind;

struct AnalyzeOptions {
  std::string ref, cur, select = "all", strain, emt, volume_fraction, explain, edge, split = "cgal", boundary, explain_format = "markdown";
  std::string moving_average, density_correction, vtk, walls, satake_hull = "closed", cells_vtk;
  std::string svg, svg_layers, svg_color, svg_edge, svg_snapshot = "ref", explain_figure;
  long sphere = 0, cell = 0;
  int dimension = 0;  // 0: the snapshots' own
  bool json_out = false, stress = false, contacts = false, log_stages = false, subtract_lenses = false, cells = false;
  double stiffness = 0, radius = 0;
};

std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// x0,x1,y0,y1,z0,z1, or x0,x1,y0,y1 (a 2D rectangle: z0 = z1 = 0, which a 3D snapshot refuses as a zero width).
std::array<double, 6> parse_box(const std::string& text, const std::string& what) {
  const auto v = split_list(text, ',');
  std::array<double, 6> b{};
  bool ok = v.size() == 6 || v.size() == 4;
  for (std::size_t k = 0; ok && k < v.size(); ++k) {
    char* end = nullptr;
    b[k] = std::strtod(v[k].c_str(), &end);
    ok = end != v[k].c_str() && *end == '\0' && std::isfinite(b[k]);
  }
  if (!ok)
    throw std::invalid_argument(what + " = \"" + text + "\": must be six finite numbers x0,x1,y0,y1,z0,z1 (or four, x0,x1,y0,y1, in 2D)");
  return b;
}

// --strain LIST: the definitions asked, each once ("all": every one of the snapshots' dimension, resolved by
// the pipeline; an unknown name is refused there by analysis::validate).
std::vector<std::string> parse_strains(const std::string& list) {
  std::vector<std::string> strains;
  for (const auto& s : split_list(list, ',')) {
    if (s == "all") return {"all"};
    if (std::find(strains.begin(), strains.end(), s) == strains.end()) strains.push_back(s);
  }
  return strains;
}

// --density-correction hcp | PHI: phi_reference of sec. 5.2.4 (hcp = pi / (3 sqrt 2)).
double parse_density_reference(const std::string& text) {
  if (text == "hcp") return M_PI / (3 * std::sqrt(2.0));
  char* end = nullptr;
  const double phi = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0')
    throw std::invalid_argument("--density-correction " + text + ": must be hcp or a volume fraction in (0, 1]");
  return phi;
}

// --moving-average DIR[:K] (sec. 4.4.2, Table 7: K = 11 by default).
analysis::MovingAverageOptions parse_moving_average(const std::string& text) {
  analysis::MovingAverageOptions mo;
  const auto colon = text.find(':');
  mo.direction = analysis::parse_shift_direction(text.substr(0, colon));
  if (colon != std::string::npos) {
    char* end = nullptr;
    const std::string k = text.substr(colon + 1);
    const long K = std::strtol(k.c_str(), &end, 10);
    if (k.empty() || *end != '\0' || K < 1 || K > 10000)
      throw std::invalid_argument("--moving-average " + text + ": K must be an integer in 1..10000 (Table 7: 11)");
    mo.samples = int(K);
  }
  return mo;
}

// --explain KIND with --edge M-N (bagi, satake; liao, cambou, cambou_delaunay: one pair, without it the whole sum)
// or --sphere ID (bestfit), rendered as --explain-format markdown | latex.
sim::ExplainRequest parse_explain(const AnalyzeOptions& o) {
  sim::ExplainRequest e;
  e.split = o.split;
  e.format = o.explain_format;
  if (o.explain.empty()) return e;
  e.kind = explain::parse_explain_kind(o.explain);
  if (e.kind == ExplainKind::bestfit || o.edge.empty()) return e;  // the missing --sphere / --edge: analyze_files says so
  const auto v = split_list(o.edge, '-');
  char* e1 = nullptr;
  char* e2 = nullptr;
  if (v.size() == 2) e.m = std::strtol(v[0].c_str(), &e1, 10), e.n = std::strtol(v[1].c_str(), &e2, 10);
  if (v.size() != 2 || *e1 != '\0' || *e2 != '\0' || e.m <= 0 || e.n <= 0 || e.m == e.n)
    throw std::invalid_argument("--edge = \"" + o.edge + "\": must be M-N, two different sphere ids, e.g. 445-545");
  return e;
}

sim::AnalyzeFilesRequest parse_request(const AnalyzeOptions& o) {
  sim::AnalyzeFilesRequest r;
  r.reference = o.ref;
  r.current = o.cur;
  if (!o.boundary.empty())
    r.snapshot.boundary = o.boundary == "periodic" ? core::Boundary::periodic
                          : o.boundary == "walls"  ? core::Boundary::walls
                                                   : core::Boundary::open;
  if (o.radius > 0) r.snapshot.radius = o.radius;
  r.snapshot.walls = o.walls;
  auto& q = r.analysis;
  q.strains = parse_strains(o.strain);
  q.selection = o.select;
  q.stress = o.stress;
  if (!o.emt.empty()) q.emt = o.emt == "tav" ? analysis::EmtConvention::tav : analysis::EmtConvention::canonical;
  if (!o.density_correction.empty()) {
    if (!q.emt) throw std::invalid_argument("--density-correction " + o.density_correction + ": needs --emt (it scales the EMT)");
    q.density_reference = parse_density_reference(o.density_correction);
  }
  q.contacts = o.contacts;
  q.sphere = o.sphere;
  q.stiffness = o.stiffness;
  q.subtract_lenses = o.subtract_lenses;
  q.dimension = o.dimension;
  q.cells = o.cells;
  q.satake_hull = o.satake_hull == "dropped" ? analysis::SatakeHull::dropped : analysis::SatakeHull::closed;
  if (!o.volume_fraction.empty()) {
    const auto b = parse_box(o.volume_fraction, "--volume-fraction");
    analysis::AlignedBox<double> box;
    for (std::size_t k = 0; k < 3; ++k) box.low[k] = b[2 * k], box.high[k] = b[2 * k + 1];
    q.volume_fraction_box = box;
  }
  if (!o.moving_average.empty()) q.moving_average = parse_moving_average(o.moving_average);
  if (o.log_stages) q.on_stage = [](const std::string& name) { std::cerr << "grainproof analyze: stage " << name << "\n"; };
  r.vtk_file = o.vtk;
  r.cells_vtk_file = o.cells_vtk;
  r.svg = {o.svg, o.svg_layers, o.svg_color, o.svg_edge, o.svg_snapshot == "cur"};
  r.volume_fraction_text = o.volume_fraction;
  r.explain = parse_explain(o);
  r.on_warning = [](const std::string& w) { std::cerr << "grainproof analyze: warning: " << w << "\n"; };
  return r;
}

// FILE.svg -> FILE.pdf with rsvg-convert (librsvg), for the LaTeX explanation's \includegraphics: LaTeX cannot
// include SVG, and the PDF is the same drawing (vector), converted by the tool that renders SVG for GNOME.
void svg_to_pdf(const std::string& svg, const std::string& pdf) {
  std::vector<std::string> args = {"rsvg-convert", "-f", "pdf", "-o", pdf, svg};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), ::environ) != 0)
    throw std::runtime_error("--explain-figure " + svg +
                             " with --explain-format latex: needs rsvg-convert (librsvg2-bin) on PATH to "
                             "turn the SVG into the PDF the LaTeX document includes; not found");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("--explain-figure " + svg + ": rsvg-convert failed to write " + pdf);
}

// --cell N and --explain-figure FILE.svg (lib/explain explain.hpp): the explanation made again with them, and the
// picture written beside it (Markdown links FILE.svg; LaTeX includes FILE.pdf, converted by rsvg-convert).
void explain_with_figure(const AnalyzeOptions& o, const sim::ExplainRequest& e, sim::AnalyzeFilesResult& r) {
  if (o.explain.empty()) {
    if (o.cell != 0) throw std::invalid_argument(fmt::format("--cell {}: needs --explain kruyt_rothenburg|kuhn|cambou_dedecker", o.cell));
    if (!o.explain_figure.empty()) throw std::invalid_argument("--explain-figure " + o.explain_figure + ": needs --explain KIND");
    return;
  }
  if (o.cell == 0 && o.explain_figure.empty()) return;
  explain::ExplainOptions x;
  x.kind = e.kind;
  x.m = e.m;
  x.n = e.n;
  x.sphere = r.request.sphere;
  x.split = e.split;
  x.cell = o.cell;
  x.figure = o.explain_figure;
  const auto format = explain::parse_format(e.format);
  const auto doc = explain::explain_analysis(r.request, r.result, x);
  if (!x.figure.empty()) {
    io::write_file_atomically(x.figure, explain::render_svg(r.request, r.result, explain::explain_figure_svg(r.request, r.result, x)));
    if (format == explain::Format::latex) svg_to_pdf(x.figure, explain::figure_pdf_name(x.figure));
  }
  r.explanation = explain::render(doc, format);
}

int analyze(const AnalyzeOptions& o) {
  const auto request = parse_request(o);
  if (o.cell < 0) throw std::invalid_argument(fmt::format("--cell {}: a cell number is 1 or more", o.cell));
  auto r = sim::analyze_files(request);
  explain_with_figure(o, request.explain, r);
  if (o.json_out)
    std::cout << sim::analyze_files_json(r).dump(1) << "\n";
  else
    std::cout << sim::analyze_files_text(r);
  return exit_ok;
}

}  // namespace

void register_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand(
      "analyze",
      "Micromechanics of a snapshot pair (thesis ch. 2): strains by best-fit (eqs. 30-33), Liao (eq. 39), Cambou (eqs. 40-41), "
      "Bagi (eqs. 12-21) and Satake (eqs. 44-56); stress (eq. 11); EMT (eq. 74 / eq. 147); exact box volume fractions");
  cmd->footer(
      "Snapshots: PATH or PATH:WHICH, PATH a grainproof run directory, a MercuryDPM .data file or a LAMMPS dump custom file "
      "(id x y z [radius]); WHICH = first | last | #K | a time (s; dump: timestep). Without WHICH --ref takes the first "
      "snapshot, --cur the last. A LAMMPS wall dump (no periodic BOX BOUNDS) takes each snapshot's walls from its wall "
      "file (--walls, default grainproof.walls beside it), as import lammps does. Only what is asked is computed "
      "(--log-stages lists the stages). Strain gradients are e_ij = du_i/dx_j; the symmetric part is the strain. 2D snapshots "
      "(a MercuryDPM 2D .data file, or --dimension 2): disks in the x-y plane, 2x2 gradients and stress (per unit area), "
      "volumes are areas; --select box:... ignores its z range. Exit 0 ok, 1 failed, 2 bad usage or input.");
  cmd->add_option("--ref", o->ref, "reference snapshot (PATH[:WHICH])")->required();
  cmd->add_option("--cur", o->cur, "current snapshot (PATH[:WHICH])")->required();
  cmd->add_option("--select", o->select,
                  "all | center:N | box:x0,x1,y0,y1,z0,z1 | division:D (Table 14's center sub-cell of the box cut D times per "
                  "axis) -- spheres, cells and contacts used");
  cmd->add_option("--strain", o->strain,
                  "comma list of bestfit (eqs. 30-33), liao (eq. 39), cambou (eq. 40), cambou_delaunay (eq. 41), bagi (eqs. 12-21, "
                  "Delaunay space cells), satake (eqs. 44-56, power diagram), or all");
  cmd->add_flag("--stress", o->stress, "average stress of the current snapshot, eq. (11), tension positive (needs --stiffness)");
  cmd->add_option("--emt", o->emt, "static EMT of the current snapshot: eq74 (eq. 74, needs --stiffness) or tav (eq. 147, C/(2k))")
      ->check(CLI::IsMember({"eq74", "tav"}))
      ->expected(0, 1)
      ->default_str("eq74");
  cmd->add_option("--volume-fraction", o->volume_fraction,
                  "x0,x1,y0,y1,z0,z1: exact volume fraction of that box (current snapshot); 2D: x0,x1,y0,y1, the exact area "
                  "fraction of that rectangle");
  cmd->add_option("--moving-average", o->moving_average,
                  "DIR[:K]: moving-average volume fraction (sec. 4.4.2, Table 7), the 3x3x3 center cell shifted along x, y, z "
                  "or diagonal in K steps (default 11), current snapshot");
  cmd->add_flag("--subtract-lenses", o->subtract_lenses,
                "--volume-fraction / --moving-average: subtract the overlap lenses of touching spheres inside the box");
  cmd->add_option("--density-correction", o->density_correction,
                  "with --emt: also C phi_ref / phi_measured (sec. 5.2.4), phi_measured the exact volume fraction of the "
                  "selection's box (else the packing's); phi_ref a number or hcp (pi/(3 sqrt2))");
  cmd->add_flag("--contacts", o->contacts,
                "contact network of the current snapshot against the exact HCP (sec. 5.2.2; with --sphere: Table 9/11/12 listing)");
  cmd->add_option("--stiffness", o->stiffness, "contact stiffness k, N/m (forces k delta)");
  cmd->add_option("--explain", o->explain,
                  "worked computation, 2D or 3D, each step with its thesis equation: bagi or satake (--edge M-N), bestfit "
                  "(--sphere ID), liao, cambou, cambou_delaunay (--edge M-N for one pair, else the whole sum), 2D: "
                  "kruyt_rothenburg, kuhn (one contact polygon / void cell), cambou_dedecker (one Delaunay triangle), "
                  "--cell N or --edge M-N")
      ->check(
          CLI::IsMember({"bagi", "satake", "bestfit", "liao", "cambou", "cambou_delaunay", "kruyt_rothenburg", "kuhn", "cambou_dedecker"}));
  cmd->add_option("--explain-format", o->explain_format,
                  "markdown (default) or latex (a standalone LaTeX document of the same explanation)")
      ->check(CLI::IsMember({"markdown", "latex"}));
  cmd->add_option("--edge", o->edge, "edge M-N (sphere ids) for --explain bagi|satake|liao|cambou|cambou_delaunay");
  cmd->add_option("--sphere", o->sphere, "sphere id for --explain bestfit or --contacts");
  cmd->add_option("--cell", o->cell,
                  "cell N (1-based, the order of cells.<name> in --cells --json) for --explain kruyt_rothenburg|kuhn|"
                  "cambou_dedecker (default: --edge M-N, the cell on the left of M -> N, else cell 1)");
  cmd->add_option("--explain-figure", o->explain_figure,
                  "FILE.svg: the picture of the explained edge or cell (2D: bagi, satake, kruyt_rothenburg, kuhn, "
                  "cambou_dedecker), linked from the Markdown as written; with --explain-format latex also FILE.pdf "
                  "(rsvg-convert), included by the LaTeX document");
  cmd->add_option("--split", o->split,
                  "octahedron split for Bagi's exact print: cgal (the tessellation's) or thesis (Fig. 36, Table 16), or "
                  "upper:U,lower:L (theory/hcp/space_cells.hpp)");
  cmd->add_option("--boundary", o->boundary, "override the snapshots' boundary: periodic | walls | open")
      ->check(CLI::IsMember({"periodic", "walls", "open"}));
  cmd->add_option("--dimension", o->dimension,
                  "2 | 3: analyse the snapshots as 2D disks in the x-y plane (z ignored; 2x2 strains and stress, areas) or 3D "
                  "spheres, whatever the files say (a LAMMPS dump or data file does not say; a MercuryDPM 2D .data file is 2D)")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_option("--satake-hull", o->satake_hull,
                  "satake on an open or walled packing with everything selected: closed (the convex hull's boundary term, "
                  "exact for affine fields; the default) or dropped (the open faces left out, eq. 56 as the thesis' Table 23)")
      ->check(CLI::IsMember({"closed", "dropped"}));
  cmd->add_option("--radius", o->radius, "sphere radius for a LAMMPS dump without a radius column");
  cmd->add_option("--walls", o->walls,
                  "wall file of a LAMMPS wall dump (default: grainproof.walls beside the dump, if present): each snapshot's "
                  "walls are its TIMESTEP's line, as in import lammps");
  cmd->add_option("--vtk", o->vtk,
                  "FILE.vtu: the spheres at their current positions with displacement and the per-particle strains bagi_strain, "
                  "bestfit_strain (9 components) and their NAME_valid flags, for ParaView");
  cmd->add_flag("--cells", o->cells,
                "per-cell results of the strains asked that have cells (lib/analysis/cells.hpp): bagi (Delaunay tetrahedra / "
                "triangles, eq. 14 each), satake (the regular tetrahedra / triangles; 3D: --select all and, on a bounded packing, "
                "--satake-hull closed), 2D kruyt_rothenburg, kuhn, cambou_dedecker; bestfit, liao, cambou and cambou_delaunay "
                "have none. --json: cells.<name> = [{vertices (ids, ccw in 2D), area (2D) or volume (3D), gradient}]; else a "
                "summary (cells, total measure)");
  cmd->add_option("--cells-vtk", o->cells_vtk,
                  "FILE.vtm (3D): a ParaView multiblock of FILE_bagi_cells.vtu (Delaunay tetrahedra with gradient, strain), "
                  "FILE_satake_cells.vtu and FILE_satake_faces.vtu (the power faces, piece by piece, with area, h_c, l_c, the "
                  "contact's ids); implies --cells");
  cmd->add_option("--svg", o->svg,
                  "FILE.svg: a picture of a 2D snapshot (standalone SVG): disks, contacts, cells, triangulations, the vectors of "
                  "one edge, cells coloured by a strain component (the layers: --svg-layers)");
  cmd->add_option("--svg-layers", o->svg_layers,
                  "comma list of color, particles, power (power / Voronoi cells), delaunay, cells (cells:NAME: the cells of "
                  "definition NAME, e.g. cells:kuhn), contacts, box, ids, vectors, or all (default box,particles,contacts; "
                  "color and vectors are added by --svg-color and --svg-edge)");
  cmd->add_option("--svg-color", o->svg_color,
                  "NAME:COMP: fill the cells of definition NAME (asked in --strain) by component COMP of its per-cell gradient: "
                  "e11 e12 e21 e22 (e_ij = du_i/dx_j) or s11 s12 s22 (symmetric part), with a colour bar");
  cmd->add_option("--svg-edge", o->svg_edge,
                  "M-N: draw the vectors of edge M-N (disk ids): l, Bagi's d (eq. 20), Satake's h (eq. 50), the b^k and a^k of "
                  "the Delaunay triangles around it (eqs. 15-16)");
  cmd->add_option("--svg-snapshot", o->svg_snapshot, "ref | cur: the snapshot --svg draws (default ref)")
      ->check(CLI::IsMember({"ref", "cur"}));
  cmd->add_flag("--json", o->json_out,
                "print one JSON object (strain.<name>{gradient, symmetric, volume, n_used}, cells.<name>, stress, emt, ...)");
  cmd->add_flag("--log-stages", o->log_stages, "print each computation stage on stderr as it starts");
  cmd->callback([o, cmd] {
    try {
      if (cmd->count("--emt") && o->emt.empty()) o->emt = "eq74";
      set_exit_code(analyze(*o));
    } catch (const std::invalid_argument& e) {
      std::cerr << "grainproof analyze: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::runtime_error& e) {
      std::cerr << "grainproof analyze: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::domain_error& e) {  // a singular fit: the input's points or branches span too few dimensions
      std::cerr << "grainproof analyze: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::exception& e) {
      std::cerr << "grainproof analyze: " << e.what() << "\n";
      set_exit_code(exit_failed);
    }
  });
}

}  // namespace grainproof::cli
