#include "lib/report/theory_report.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lib/report/builder.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report {

using nlohmann::json;

namespace {

const char* const voigt_names[6] = {"11", "22", "33", "23", "13", "12"};

// A value as the thesis prints it, from verify/thesis-printed.json (the only place its numbers are typed in):
// the first printed form of `quantity`, descending into `index` for a vector or matrix; "?" if absent.
std::string printed(const std::string& quantity, std::vector<std::size_t> index = {}) {
  const auto all = theory::thesis_printed(quantity);
  for (const auto& p : all) {
    const nlohmann::json* v = &p;
    for (std::size_t i : index) {
      if (!v->is_array() || i >= v->size()) {
        v = nullptr;
        break;
      }
      v = &(*v)[i];
    }
    if (v && v->is_string()) {
      const std::string s = v->get<std::string>();
      if (s.find_first_of("0123456789") != std::string::npos && s.find("sqrt") == std::string::npos) return s;
    }
  }
  return "?";
}

// An exact number object as inline math.
std::string ex(const json& num) {
  if (!num.contains("exact") || num["exact"].is_null()) return num.value("decimal", std::string("?"));
  return "$" + radical_latex(num["exact"].get<std::string>()) + "$";
}
std::string dec(const json& num, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, num["value"].get<double>());
  return buf;
}
std::string vec_ex(const json& v) { return "(" + ex(v[0]) + ", " + ex(v[1]) + ", " + ex(v[2]) + ")"; }

std::string matrix_latex(const json& m, const std::string& prefix = "") {
  std::string s = prefix + "\\begin{pmatrix}";
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = 0; j < m[i].size(); ++j) {
      s += (j ? " & " : "") + radical_latex(m[i][j]["exact"].get<std::string>());
    }
    s += i + 1 < m.size() ? " \\\\ " : "";
  }
  return s + "\\end{pmatrix}";
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.3f %%", v * 100.0);
  return buf;
}

void overview(ReportBuilder& r, const json& t) {
  r.paragraph(
      "Every quantity below is computed by `grainproof theory` in exact arithmetic: the field "
      "$\\mathbb{Q}(\\sqrt2,\\sqrt3)$, whose elements $a + b\\sqrt2 + c\\sqrt3 + d\\sqrt6$ have rational "
      "$a,b,c,d$ (GMP), with exact equality and sign. Volumes of spheres keep $\\pi$ as a symbolic factor. "
      "Lengths are in units of the branch length $l = 2a - \\delta$ unless a value is marked SI. "
      "The same numbers are re-derived independently by the SymPy oracle (`tests/oracle`) and compared exactly "
      "in the test suite. Decimals are rounded from 30-digit MPFR values.");
  r.paragraph(std::string("Units: ") + t["units"].get<std::string>() + ".");
}

void contact_network(ReportBuilder& r, const json& t) {
  r.heading(1, "Contact network (sec. 3.2.1, eqs. 59-67)");
  r.paragraph(
      "The normals are derived from the lattice: sphere 1 at the origin of an A layer, its 12 nearest neighbours "
      "found at exact distance $l$, numbered as in Fig. 14 (2-7 in the layer counter-clockwise from $+x$, 8-10 "
      "above, 11-13 below). A B sphere has the y-components of contacts 8-13 flipped (eq. 67).");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t c = 0; c < 12; ++c)
    rows.push_back({t["contact_labels"][c].get<std::string>(), vec_ex(t["normals_A"][c]), vec_ex(t["normals_B"][c])});
  r.table({"contact", "$\\hat n^A$ (eq. 66)", "$\\hat n^B$ (eq. 67)"}, rows);
}

void elastic_moduli(ReportBuilder& r, const json& t) {
  r.heading(1, "Fabric and elastic modulus tensor (sec. 3.3, eqs. 68-81)");
  r.paragraph(
      "Voigt order 11, 22, 33, 23, 13, 12; the matrices hold tensor components $C_{ijkl}$. The fabric of "
      "contact 1-8 (eq. 78, without the prefactor):");
  r.math_block(matrix_latex(t["fabric_voigt_per_contact_A"][6], "\\sum n_in_jn_kn_l\\Big|_{1-8} = "));
  r.paragraph("Summed over the 12 contacts of an A sphere (eq. 79); the B sphere gives the same sum exactly (eq. 81):");
  r.math_block(matrix_latex(t["fabric_voigt"], "\\sum_{c=1}^{12} n_in_jn_kn_l = "));
  r.paragraph(
      "Normalisation used everywhere in grainproof: $C = \\frac{1}{V}\\sum_c k\\,l^2\\,n\\otimes n\\otimes n\\otimes n$, "
      "each contact counted once. A periodic cell of volume $\\sqrt2\\,l^3$ holds 12 contacts, so in units of $k/l$:");
  r.math_block(matrix_latex(t["emt_affine_voigt"], "C^{\\mathrm{affine}} = \\frac{k}{l}"));
  const auto& conv = t["emt_conventions"];
  r.bullets(
      {"eq. 74: $\\frac1V\\sum_p k\\sum_c \\frac{l^2}{2}nnnn$ counts every contact from both spheres with "
       "$l^2/2$: identical to the normalisation above.",
       "eq. 147 (the TAV tool): $C^* = \\frac NV\\frac{l^2}{4}\\sum_c nnnn$ without $k$; $kC^* = C/2$. For the "
       "perfect periodic packing at the thesis' $l$, $C^*_{1111} = " +
           radical_latex(conv["eq147_tav"]["perfect_periodic_per_metre"][0][0]["exact"].get<std::string>()) +
           "\\,\\mathrm{m}^{-1} \\approx " + dec(conv["eq147_tav"]["perfect_periodic_per_metre"][0][0], 6) + "$ (the thesis prints " +
           printed("sim/eq156", {0, 0}) + " for its run, eq. 156, with its own box volume).",
       "eq. 149/157: $nnnn = C^*\\,4V/(Nl^2)$ inverts eq. 147; eq. 153: $nnnn = C\\,2V/(Nl^2)$ inverts the "
       "normalisation above. Both recover the fabric of eq. 79."});
}

void internal_relaxation(ReportBuilder& r, const json& t) {
  r.heading(1, "Internal relaxation of the two-sphere basis (not in the thesis)");
  r.paragraph(
      "HCP is a lattice with a basis of two spheres (A and B). Under a homogeneous strain the B sublattice can "
      "shift by $s$ relative to A. With nearest-neighbour linear springs the energy per cell is "
      "$\\frac{k}{2}\\sum_{\\text{bonds}}(l\\,n\\cdot\\varepsilon n + [\\text{A-B}]\\,n\\cdot s)^2$; minimising over $s$ "
      "gives $M s = -l\\,B(\\varepsilon)$ with $M = \\sum_{A\\to B} nn^T$ and $B(\\varepsilon) = \\sum_{A\\to B}(n\\cdot\\varepsilon n)n$, "
      "summed over the six A-B bonds of an A sphere:");
  r.math_block(matrix_latex(t["internal_shift_stiffness"], "M = "));
  r.paragraph("The internal shift per unit Voigt strain (engineering shear; columns 11, 22, 33, 23, 13, 12), in units of $l$:");
  r.math_block(matrix_latex(t["internal_shift"], "s = ") + "\\,\\varepsilon_{\\mathrm{Voigt}}");
  r.paragraph("Relaxed elastic constants, $C^{\\mathrm{relaxed}} = C^{\\mathrm{affine}} - \\frac{1}{V}B^TM^{-1}B$ (units $k/l$):");
  r.math_block(matrix_latex(t["emt_relaxed_voigt"], "C^{\\mathrm{relaxed}} = \\frac{k}{l}"));
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> changed;
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = I; J < 6; ++J) {
      const auto& a = t["emt_affine_voigt"][I][J];
      const auto& b = t["emt_relaxed_voigt"][I][J];
      const auto& d = t["emt_relaxed_minus_affine"][I][J];
      if (a["exact"] == "0" && b["exact"] == "0") continue;
      const double rel = a["value"].get<double>() != 0 ? d["value"].get<double>() / a["value"].get<double>() : 0.0;
      const std::string name = std::string("C") + voigt_names[I] + voigt_names[J];
      rows.push_back({name, ex(a), ex(b), ex(d), d["exact"] == "0" ? "unchanged" : percent(rel)});
      if (d["exact"] != "0") changed.push_back(name + " " + percent(rel));
    }
  r.table({"entry", "affine", "relaxed", "relaxed - affine", "relative change"}, rows);
  std::string list;
  for (std::size_t i = 0; i < changed.size(); ++i) list += (i ? ", " : "") + changed[i];
  r.paragraph("Entries changed by the relaxation: " + list +
              ". All other entries, including $C_{33}$, $C_{13}$, $C_{44}$ and $C_{55}$, are unchanged: the shift couples only to "
              "$\\varepsilon_{11}-\\varepsilon_{22}$ and $\\gamma_{12}$, and the relaxed tensor still satisfies the hexagonal "
              "relation $C_{66} = (C_{11}-C_{12})/2$.");
  auto rel_change = [&](std::size_t I, std::size_t J) {
    return percent(t["emt_relaxed_minus_affine"][I][J]["value"].get<double>() / t["emt_affine_voigt"][I][J]["value"].get<double>());
  };
  r.paragraph("What it explains in the thesis: sec. 5.2.4 finds the periodic EMT from stress-strain slopes about " +
              printed("sim/sec524/periodic/snapshots_diagonal_deviation") +
              " % below eq. 79 in the first two diagonal entries and $C_{1122}$ too high; the relaxed tensor differs by " +
              rel_change(0, 0) + " in $C_{1111}$ and $C_{2222}$ and by " + rel_change(0, 1) +
              " in $C_{1122}$, while the $C_{33}$-related entries agree -- as the thesis observed. The thesis' Table 19 relative "
              "displacements of the x-compression (P_1000_x) contain a y-component of " +
              printed("sim/table19/1-8/du", {1}) + " m on every A-B edge: that is the internal shift (predicted below).");
  const auto& p19 = t["table19_prediction"];
  std::vector<std::vector<std::string>> r19;
  for (const auto& row : p19["delta_u"]) {
    const auto& du = row["delta_u"];
    r19.push_back({row["edge"].get<std::string>(), dec(du[0], 4), dec(du[1], 4), dec(du[2], 4)});
  }
  r.paragraph("Predicted $\\Delta u^{mn} = u^m - u^n$ (m) for the thesis' P_1000_x run ($\\varepsilon_{xx} = " +
              radical_latex(p19["strain_xx"]["exact"].get<std::string>()) + "$, harmonic springs); compare the thesis' Table 19:");
  r.table({"edge", "$\\Delta u_1$", "$\\Delta u_2$", "$\\Delta u_3$"}, r19);
  const auto& pre = t["emt_prestressed"];
  r.paragraph("Pre-stressed springs (rest length $2a$, force $k\\delta$ at the reference), at the thesis' $\\delta/l = " +
              radical_latex(pre["delta_over_l"]["exact"].get<std::string>()) + "$: " + pre["definition"].get<std::string>() +
              ". $C^{\\mathrm{affine}}_{1111} = " + dec(pre["affine_voigt"][0][0], 10) +
              "$, $C^{\\mathrm{relaxed}}_{1111} = " + dec(pre["relaxed_voigt"][0][0], 10) +
              "$ (units $k/l$); the exact slope $\\partial C^{\\mathrm{affine}}/\\partial(\\delta/l)$ is:");
  r.math_block(matrix_latex(pre["affine_voigt_d_dx"], "\\frac{\\partial C^{\\mathrm{affine}}}{\\partial(\\delta/l)} = \\frac{k}{l}"));
  r.paragraph(
      "A DEM stress-strain slope measures neither of these exactly but the tangent of the Cauchy stress of eq. 11 "
      "(tension positive, current volume) of the pre-stressed crystal, whose reference stress is $\\sigma_0 = " +
      radical_latex(pre["prestress"][0][0]["exact"].get<std::string>()) +
      "\\,k/l\\cdot I$: the relaxed tangent has $d\\sigma_{11}/d\\varepsilon_{11} = " + dec(pre["stress_strain_relaxed_voigt"][0][0], 10) +
      "$ and $d\\sigma_{22}/d\\varepsilon_{11} = " + dec(pre["stress_strain_relaxed_voigt"][1][0], 10) +
      "$ (units $k/l$); the transverse entries exceed the elastic constants by $-\\sigma_0\\,\\mathrm{tr}\\,\\varepsilon$. "
      "These are the references of the validation cases `verify/cases/emt_slopes_*`.");
}

void unit_cell(ReportBuilder& r, const json& t) {
  r.heading(1, "Unit cell and volume fraction (secs. 3.4-3.5, eqs. 82-90)");
  const auto& u = t["unit_cell"];
  r.bullets({"eq. 84: $b = \\tfrac12 l\\tan 30^\\circ = " + radical_latex(u["triangle_height"]["exact"]) + "\\,l$",
             "eq. 85: $A_{\\triangle} = \\tfrac12\\cdot\\tfrac l2\\cdot b = " + radical_latex(u["triangle_area"]["exact"]) + "\\,l^2$",
             "eq. 86: $A_{hex} = 12A_{\\triangle} = " + radical_latex(u["hexagon_area"]["exact"]) + "\\,l^2$",
             "eq. 87: $h_{hex} = 2\\sqrt{2/3}\\,l = " + radical_latex(u["prism_height"]["exact"]) + "\\,l$",
             "eq. 88: $V_{cell} = " + radical_latex(t["unit_cell_volume"]["exact"]) +
                 "\\,l^3$; independently $|\\det(a_1,a_2,c)| = " + radical_latex(u["lattice_volume"]["exact"]) + "\\,l^3$",
             "eq. 89: $V_{s\\in cell} = " + radical_latex(t["sphere_volume_per_cell"]["exact"]) + "\\,l^3$",
             "eq. 90: $\\eta = " + radical_latex(t["volume_fraction"]["exact"]) + " = " +
                 t["volume_fraction"]["decimal"].get<std::string>().substr(0, 14) + "\\ldots$"});
  const auto& ov = t["volume_fraction_overlap"];
  r.paragraph("With overlap (thesis parameters $a = " + radical_latex(ov["radius"]["exact"]) +
              "$ m, $\\delta = " + radical_latex(ov["overlap"]["exact"]) +
              "$ m): the spheres sit on a lattice of spacing $l = 2a-\\delta < 2a$, so sphere volume over box volume is $\\eta = " +
              dec(ov["sphere_volume_over_box"], 8) +
              "$ (what the DEM ene files report); subtracting the 6 lenses per sphere "
              "(two caps of height $\\delta/2$ each, " +
              dec(ov["lens_volume"], 4) + " m$^3$) gives the solid fraction $" + dec(ov["solid_fraction_lens_corrected"], 8) +
              "$. The thesis' periodic " + printed("periodic_volume_fraction") +
              " (sec. 5.2.1) is therefore not explained by the overlap: the overlap raises " + dec(t["volume_fraction"], 5) + " only to " +
              dec(ov["sphere_volume_over_box"], 5) + ", which is the " + printed("wall_volume_fraction_limit") +
              " the thesis itself finds for large wall packings.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& w : t["wall_counts"])
    rows.push_back({std::to_string(w["n"].get<int>()), std::to_string(w["p"].get<int>()), std::to_string(w["q"].get<int>()),
                    std::to_string(w["N"].get<long long>()), dec(w["volume"], 6), dec(w["volume_fraction"], 6)});
  r.paragraph("Wall packings of Table 6: $N = (4np-2p-n)q$ (eq. 141), walls at eqs. 138-140, $\\eta = N\\frac43\\pi a^3/V$:");
  r.table({"n", "p", "q", "N", "V (m$^3$)", "volume fraction"}, rows);
  const auto& fit = t["wall_fit_eq142"];
  r.paragraph("The least-squares line through these 11 exact points, $\\eta N = " + dec(fit["slope"], 5) + "\\,N " +
              dec(fit["intercept"], 6) +
              "$, reproduces the thesis' trend line (eq. 142); but its slope is not the limit: "
              "the exact large-packing limit of eqs. 138-141 is $\\eta_\\infty = " +
              dec(t["wall_volume_fraction_limit"], 8) +
              "$, the periodic value, because the wall gap is a surface effect ($\\propto N^{2/3}$) that a straight line in "
              "$N$ cannot represent.");
}

void energy(ReportBuilder& r, const json& t) {
  r.heading(1, "Potential energy density (sec. 3.6, eqs. 91-115)");
  const auto& e = t["energy"];
  r.paragraph(
      "Per contact $u^c = \\tfrac12\\sigma^c:\\varepsilon^c = \\tfrac12 k'\\delta'^2(nn:nn)/V$ (eqs. 92-94), in units "
      "$k\\delta^2/V_{cell}$:");
  r.table({"type", "example", "one contact", "six contacts"},
          {{"1 (half length in the cell, eq. 101-102)", "1-3", ex(e["per_contact"]["type1"]), ex(e["per_type"]["type1"])},
           {"2 (whole contact, eq. 104-105)", "1-8", ex(e["per_contact"]["type2"]), ex(e["per_type"]["type2"])},
           {"3 (half volume, eq. 109-110)", "8-9", ex(e["per_contact"]["type3"]), ex(e["per_type"]["type3"])}});
  r.paragraph(
      "Total (eq. 112) " + ex(e["cell_total"]) + ", the same as 12 full contacts of $\\tfrac12 k\\delta^2$ (eq. 115, " +
      ex(e["from_contact_count"]) + "); $u = " + radical_latex(t["energy_density_coefficient"]["exact"]) +
      "\\,k\\delta^2/l^3$ (eq. 114). At the thesis parameters ($k = 10^5$ N/m, $\\delta = 10^{-6}$ m, $a = 1.07\\cdot10^{-3}$ m): $u = " +
      dec(t["thesis_parameters"]["energy_density"], 8) + "$ J/m$^3$ (eq. 146).");
}

void satake(ReportBuilder& r, const json& t) {
  r.heading(1, "Dirichlet cells and Satake's dual branch vectors (secs. 2.4, 5.3.3, eqs. 44-56, 191-199)");
  r.paragraph(
      "The Dirichlet (Voronoi) cell of sphere 1 is the intersection of the 12 bisector half-spaces "
      "$x\\cdot n_{1j} \\le l/2$ (the second shell only touches it at the 6 octahedral corners, proved in "
      "`tests/theory/dirichlet_test.cpp`). It is the trapezo-rhombic dodecahedron: volume " +
      ex(t["voronoi_cell_volume"]) + " $l^3$ (half the periodic cell), 14 corners:");
  std::vector<std::vector<std::string>> vrows;
  for (const auto& v : t["voronoi_vertices_A"]) vrows.push_back({vec_ex(v)});
  r.table({"corner of the A cell (units $l$; Table 21)"}, vrows);
  std::vector<std::vector<std::string>> frows;
  for (std::size_t c = 0; c < 12; ++c) {
    const auto& f = t["voronoi_faces_A"][c];
    frows.push_back({f["contact"].get<std::string>(), f["shape"].get<std::string>(), ex(f["area"]), vec_ex(t["dual_branch_A"][c]),
                     ex(t["contact_volumes_A"][c])});
  }
  r.paragraph(
      "Faces, dual branch vectors $h = S\\,n_{1\\to j}$ (eq. 49, $n$ the outward normal of the face of cell 1) and "
      "contact-region volumes $V_c = l_c\\cdot h_c/3$ (eq. 51):");
  r.table({"contact", "face", "area $S$ ($l^2$)", "$h$ ($l^2$)", "$V_c$ ($l^3$)"}, frows);
  const auto& w = t["voronoi_worked"];
  r.paragraph("Face 1-2 (Fig. 39) is a trapezoid with parallel sides " + ex(w["face_1-2"]["short_side"]) + " and " +
              ex(w["face_1-2"]["long_side"]) + " at distance " + ex(w["face_1-2"]["height"]) + ": rectangle " +
              ex(w["face_1-2"]["rectangle_area"]) + " plus two right triangles " + ex(w["face_1-2"]["triangles_area"]) +
              " gives $S^{1-2} = " + radical_latex(t["voronoi_face_areas_A"][0]["exact"]) +
              " = 1/\\sqrt8$ (eq. 194). "
              "Face 1-8 is not a square: its sides are " +
              ex(w["face_1-8"]["side_length"]) +
              " $= \\sqrt{3/8}$ as the thesis "
              "says, but its diagonals are " +
              ex(w["face_1-8"]["short_diagonal"]) + " and " + ex(w["face_1-8"]["long_diagonal"]) + ", so it is a rhombus of area " +
              ex(w["face_1-8"]["area"]) +
              " -- congruent with the 'diamond' 1-10, as the "
              "three-fold symmetry of the HCP about $z$ requires. All 12 faces have the same area and all 12 contact regions "
              "the same volume $\\sqrt2/12\\,l^3$; their sum over a periodic cell is " +
              ex(t["satake_representative_volume"]) +
              " $l^3$, the cell volume of eq. 172 (the thesis' eq. 198 gets 1.4428 $l^3$ from the wrong square).");
  std::vector<std::vector<std::string>> crows;
  for (const auto& [key, c] : t["dirichlet_centers"].items()) crows.push_back({key, vec_ex(c)});
  r.paragraph(
      "Dirichlet centers (eqs. 44-48) of the Delaunay cells around sphere 1 (sphere numbers of Figs. 14/33; 16-19 "
      "complete the second shell). For equal radii eq. 47 is the circumcenter: the $r^2$ term multiplies "
      "$\\sum b^i = 0$. Every tetrahedron of every split of an octahedron has the octahedron's center as its "
      "Dirichlet center, which is a corner of the Dirichlet cell -- contrary to the remark in sec. 5.3.3.");
  r.table({"Delaunay cell", "Dirichlet center (units $l$)"}, crows);
  const auto& id = t["identities"];
  r.paragraph(
      "Identities over one periodic cell (one A and one B sphere, each contact once), exact: "
      "$\\sum_c l_c\\otimes h_c = " +
      matrix_latex(id["satake_sum_l_outer_h"]) + "$, $\\sum_c V_c = " + radical_latex(id["satake_sum_contact_volumes"]["exact"]) +
      "$. So Satake's strain returns any affine field exactly. For the pure internal shift of the B sublattice it gives "
      "$" +
      matrix_latex(t["satake_strain_of_internal_shift_unit_y"]) +
      "$ (shift along $y$): the six A-B dual branch "
      "vectors sum to zero, so Satake's strain does not see the internal relaxation.");
}

void bagi(ReportBuilder& r, const json& t) {
  r.heading(1, "Bagi's space cells and complementary area vectors (secs. 2.2.1, 5.3.1, eqs. 12-21, 162-172)");
  const auto& cg = t["space_cell_subdivision_cgal"];
  r.paragraph(
      "The space cells are the Delaunay tetrahedra, computed by CGAL 5.5 on the exact field (`Simple_cartesian<Q23>`, "
      "exact predicates, no rounding). The perfect HCP is degenerate: every octahedral hole has six co-spherical "
      "vertices and must be split into four tetrahedra along one of its three diagonals, each joining an A and a B "
      "sphere. CGAL's symbolic perturbation -- deterministic and independent of the insertion order (tested) -- splits "
      "the upper octahedra (A triangle below) along " +
      cg["upper_diagonal"].get<std::string>() + " and the lower ones along " + cg["lower_diagonal"].get<std::string>() +
      ". The thesis (Fig. 36, Table 18) split them along 1-14 and 1-15. grainproof names every translation-consistent "
      "choice \"upper:<u>,lower:<l>\"; the values below use the thesis' choice (\"thesis\" = \"upper:1-14,lower:1-15\") so that "
      "they can be compared with Table 18. Every tetrahedron has volume " +
      ex(t["space_cell_volume"]) + " $l^3$ (eq. 171); 12 of them and 14 edges make a periodic unit of volume " +
      ex(t["representative_volume"]) + " $l^3$ (eq. 172).");
  const auto& bw = t["bagi_worked"];
  r.heading(2, "The worked edge 1-8 (Tables 16-17, eqs. 162-170)");
  r.paragraph("The six cells that contain edge 1-8: " + [&] {
    std::string s;
    for (const auto& k : bw["cells_of_edge"]) s += (s.empty() ? "" : ", ") + k.get<std::string>();
    return s;
  }() + ". In every cell, $b^k$ is the outward area vector of the face opposite node $k$ (eq. 15) and $a^k = -b^k/3$ (eq. 16).");
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, cell] : bw["cells"].items())
    for (const auto& [node, b] : cell["b"].items()) rows.push_back({key, node, vec_ex(b), vec_ex(cell["a"][node])});
  r.table({"cell", "node $k$", "$b^k$ ($l^2$)", "$a^k$ ($l^2$)"}, rows);
  r.paragraph("Eq. 20 sums $a^{1(t)} - a^{8(t)}$ over the six cells and divides by $D+1 = 4$: $d^{1-8}$ = " +
              vec_ex(t["complementary_area"]["1-8"]) + " $l^2$ (eq. 170). The same cells surround edge 6-10, whose $d$ is " +
              vec_ex(t["complementary_area"]["6-10"]) + ".");
  r.heading(2, "All complementary area vectors (Table 18)");
  std::vector<std::vector<std::string>> drows;
  for (const auto& [edge, d] : t["complementary_area"].items())
    drows.push_back({edge, vec_ex(d), dec(d[0], 5) + ", " + dec(d[1], 5) + ", " + dec(d[2], 5)});
  r.table({"edge $m$-$n$", "$d^{mn}$ ($l^2$)", "numerical"}, drows);
  r.heading(2, "What depends on the subdivision");
  std::vector<std::vector<std::string>> srows;
  const auto& subs = t["complementary_area_subdivisions"];
  for (const auto& [name, sub] : subs.items()) {
    bool identity = true;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) identity = identity && sub["bagi_sum_l_outer_d"][i][j]["exact"] == (i == j ? "sqrt(2)" : "0");
    bool zero_shift = true;
    for (const auto& row : sub["bagi_gradient_internal_shift_unit_y"])
      for (const auto& x : row) zero_shift = zero_shift && x["exact"] == "0";
    srows.push_back(
        {name, sub["upper_diagonal"].get<std::string>() + ", " + sub["lower_diagonal"].get<std::string>(),
         identity ? "$\\sqrt2\\,I$ (exact)" : "FAILS", zero_shift ? "0" : "non-zero",
         vec_ex(sub["edges"].contains("1-2") ? sub["edges"]["1-2"]
                                             : json::array({json{{"exact", "0"}}, json{{"exact", "0"}}, json{{"exact", "0"}}}))});
  }
  r.paragraph(
      "Individual complementary area vectors depend on the split (the edges around an octahedron change; the "
      "diagonal itself changes). What does not depend on it, exactly, for all nine translation-consistent "
      "subdivisions and CGAL's: the identity $\\sum_{\\text{edges}} (x_m - x_n)\\otimes d^{mn} = V I$ (hence Bagi's strain of "
      "any affine field), and Bagi's strain of the pure internal shift, which is zero: Bagi's strain is the volume average "
      "of the gradient of a periodic piecewise-linear field.");
  r.table({"subdivision", "diagonals (upper, lower)", "$\\sum (x_m-x_n)\\otimes d$", "strain of internal shift", "$d^{1-2}$"}, srows);
}

void hand_worked(ReportBuilder& r, const json& t, const json& printed_173, const json& printed_199) {
  r.heading(1, "The hand-worked strains of sec. 5.3 redone (eqs. 173 and 199)");
  const auto& h = t["hand_worked"];
  r.paragraph(
      "Inputs: the relative displacements of Table 19 as printed (periodic 1000-sphere packing compressed by "
      "$10^{-5}$ m in $x$; the imposed strain is $\\varepsilon_{xx} = " +
      radical_latex(h["imposed_strain_xx"]["exact"]) + " = " + dec(h["imposed_strain_xx"], 6) +
      "$). Once with the thesis' printed vectors and volumes (Table 18 and "
      "$V = 1.384\\cdot10^{-8}$ for Bagi; Table 22 and $V = 1.412\\cdot10^{-8}$ for Satake), which reproduces its "
      "arithmetic, and once with the exact vectors and $V = \\sqrt2\\,l^3$, in exact arithmetic.");
  auto row_of = [](const json& m, std::size_t i, std::size_t j) { return dec(m[i][j], 4); };
  std::vector<std::vector<std::string>> rows;
  const char* names[3] = {"1", "2", "3"};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string idx = std::string(names[i]) + names[j];
      rows.push_back({"Bagi $\\bar e_{" + idx + "}$", printed_173.is_array() ? printed_173[i][j].get<std::string>() : "",
                      row_of(h["bagi_eq173"]["with_printed_vectors"], i, j), row_of(h["bagi_eq173"]["with_exact_vectors"], i, j)});
    }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const std::string idx = std::string(names[i]) + names[j];
      rows.push_back({"Satake $\\varepsilon_{" + idx + "}$", printed_199.is_array() ? printed_199[i][j].get<std::string>() : "",
                      row_of(h["satake_eq199"]["with_printed_vectors"], i, j), row_of(h["satake_eq199"]["with_exact_vectors"], i, j)});
    }
  r.table({"component", "thesis (printed)", "recomputed, printed vectors", "exact vectors"}, rows);
  r.paragraph(
      "With the exact vectors both definitions return the imposed strain $\\varepsilon_{xx}$ to the digits of "
      "the printed displacements, and no shear: the thesis' " +
      printed("sim/table23/P_1000_x/bagi") + " % (Bagi) and " + printed("sim/table23/P_1000_x/satake") +
      " % (Satake) deviations of "
      "Table 23 (P_1000_x) and its off-diagonal $\\bar e_{12}, \\bar e_{13}$ come from the errata in Table 18 "
      "($d^{9-10}$) and Table 22 (the square faces), not from the simulation. The $y$-components of Table 19 -- the "
      "internal shift -- do not enter either result, since the A-B vectors sum to zero in both definitions.");
}

std::string flat(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.dump();
  if (v.is_array()) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + flat(v[i]);
    return s + ")";
  }
  return v.dump();
}

void thesis_checks(ReportBuilder& r, const json& t) {
  r.heading(1, "Every printed value of the theory, checked");
  const auto& checks = t["thesis_checks"];
  int confirmed = 0, errata = 0, unresolved = 0;
  for (const auto& c : checks) {
    const auto st = c["status"].get<std::string>();
    (st == "confirmed" ? confirmed : st == "erratum" ? errata : unresolved)++;
  }
  r.paragraph(
      "The printed values are transcribed, as printed, in `verify/thesis-printed.json` (the only place a "
      "thesis number is typed in). Each is compared with the exact value: an exact expression must be equal "
      "exactly; a printed decimal must lie within one unit of its last printed digit. " +
      std::to_string(confirmed) + " confirmed, " + std::to_string(errata) + " errata" +
      (unresolved ? ", " + std::to_string(unresolved) + " not yet comparable" : std::string()) + ".");
  std::vector<std::vector<std::string>> err_rows, rows;
  for (const auto& c : checks) {
    const std::string printed = "`" + flat(c["printed"]) + "`";
    const std::string exact = c.contains("exact") ? "`" + flat(c["exact"]) + "`" : "";
    std::vector<std::string> row{c["where"].get<std::string>(),  c["what"].get<std::string>(), printed, exact,
                                 c["status"].get<std::string>(), c.value("reason", "")};
    if (c["status"] != "confirmed") err_rows.push_back(row);
    rows.push_back(row);
  }
  r.heading(2, "Errata");
  r.table({"where", "what", "printed", "exact", "status", "reason"}, err_rows);
  r.heading(2, "All checked values");
  r.table({"where", "what", "printed", "exact", "status", "reason"}, rows);
}

}  // namespace

namespace {
ReportBuilder build(const json& t) {
  const auto p173 = theory::thesis_printed("sim/eq173"), p199 = theory::thesis_printed("sim/eq199");
  const json printed_173 = p173.empty() ? json() : p173.front(), printed_199 = p199.empty() ? json() : p199.front();
  ReportBuilder r("grainproof: exact theory of the HCP (Drummen 2006, chapter 3 and sec. 5.3)");
  overview(r, t);
  contact_network(r, t);
  elastic_moduli(r, t);
  internal_relaxation(r, t);
  unit_cell(r, t);
  energy(r, t);
  satake(r, t);
  bagi(r, t);
  hand_worked(r, t, printed_173, printed_199);
  thesis_checks(r, t);
  return r;
}
}  // namespace

std::string theory_markdown(const json& theory) { return build(theory).markdown(); }
std::string theory_latex(const json& theory) { return build(theory).latex(); }

}  // namespace grainproof::report
