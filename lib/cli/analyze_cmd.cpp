// grainproof analyze --ref A --cur B [...]: the micromechanics of chapter 2 over all spheres of a snapshot pair
// (lib/analysis), computing only what is asked. Snapshot names: lib/io/snapshot_reader.hpp.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/analysis/analysis_json.hpp"
#include "lib/analysis/bagi.hpp"
#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/contacts.hpp"
#include "lib/analysis/rotation.hpp"
#include "lib/analysis/emt.hpp"
#include "lib/analysis/explain.hpp"
#include "lib/analysis/particle_strain.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/analysis/selection.hpp"
#include "lib/analysis/strain_bestfit.hpp"
#include "lib/analysis/stress.hpp"
#include "lib/analysis/volume_fraction.hpp"
#include "lib/cli/commands.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/snapshot_reader.hpp"
#include "lib/io/vtk_strain.hpp"

namespace grainproof::cli {

namespace {

using analysis::PointSet;
using json = nlohmann::json;

struct AnalyzeOptions {
  std::string ref, cur, select = "all", strain, emt, volume_fraction, explain, edge, split = "cgal", boundary;
  std::string moving_average, density_correction, vtk, walls;
  long sphere = 0;
  bool json_out = false, stress = false, contacts = false, log_stages = false, subtract_lenses = false;
  double stiffness = 0, radius = 0;
};

const std::vector<std::string> strain_names{"bestfit", "liao", "cambou", "cambou_delaunay", "bagi", "satake"};

std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::array<double, 6> parse_box(const std::string& text, const std::string& what) {
  const auto v = split_list(text, ',');
  std::array<double, 6> b{};
  bool ok = v.size() == 6;
  for (std::size_t k = 0; ok && k < 6; ++k) {
    char* end = nullptr;
    b[k] = std::strtod(v[k].c_str(), &end);
    ok = end != v[k].c_str() && *end == '\0';
  }
  if (!ok) throw std::invalid_argument(what + " = \"" + text + "\": must be six numbers x0,x1,y0,y1,z0,z1");
  return b;
}

std::string matrix_text(const math::Mat3<double>& m) {
  std::string s;
  for (std::size_t i = 0; i < 3; ++i) s += fmt::format("    [{:>14.6e} {:>14.6e} {:>14.6e}]\n", m(i, 0), m(i, 1), m(i, 2));
  return s;
}

struct Run {
  const AnalyzeOptions& o;
  json stages = json::array();
  void stage(const std::string& name) {
    stages.push_back(name);
    if (o.log_stages) std::cerr << "grainproof analyze: stage " << name << "\n";
  }
};

json snapshot_json(const io::Snapshot& s) {
  json j = {{"source", s.source}, {"format", s.format}, {"index", s.index}, {"snapshots", s.count}, {"time", s.time},
            {"spheres", s.points.size()},
            {"box_low", {s.points.box_low[0], s.points.box_low[1], s.points.box_low[2]}},
            {"box_length", {s.points.box_length[0], s.points.box_length[1], s.points.box_length[2]}},
            {"boundary", s.points.boundary == analysis::Boundary::periodic ? "periodic"
                         : s.points.boundary == analysis::Boundary::walls  ? "walls"
                                                                            : "open"}};
  if (s.format == "lammps-dump" && s.points.boundary == analysis::Boundary::walls)
    j["walls"] = s.walls.empty() ? "the dump's box (no wall file: a moved wall stays at its start)" : s.walls;
  return j;
}

int analyze(const AnalyzeOptions& o) {
  Run run{o};
  std::vector<std::string> strains;
  if (!o.strain.empty())
    for (const auto& s : split_list(o.strain, ',')) {
      if (s == "all") {
        strains = strain_names;
        break;
      }
      if (std::find(strain_names.begin(), strain_names.end(), s) == strain_names.end())
        throw std::invalid_argument("--strain: \"" + s + "\" is not one of all, bestfit, liao, cambou, cambou_delaunay, bagi, satake");
      if (std::find(strains.begin(), strains.end(), s) == strains.end()) strains.push_back(s);
    }
  const bool want_emt = !o.emt.empty();
  if (strains.empty() && !o.stress && !want_emt && o.volume_fraction.empty() && o.moving_average.empty() && !o.contacts &&
      o.explain.empty() && o.vtk.empty())
    throw std::invalid_argument(
        "nothing to do: give --strain LIST, --stress, --emt, --volume-fraction BOX, --moving-average DIR, --contacts, --explain or --vtk FILE");
  if (!o.density_correction.empty() && !want_emt)
    throw std::invalid_argument("--density-correction " + o.density_correction + ": needs --emt (it scales the EMT)");
  if (!o.explain.empty()) {
    if (o.explain == "bestfit" ? o.sphere == 0 : o.edge.empty())
      throw std::invalid_argument("--explain " + o.explain + " needs " + (o.explain == "bestfit" ? "--sphere ID" : "--edge M-N"));
  }
  if ((o.stress || want_emt || o.contacts) && !(o.stiffness > 0) && !(want_emt && o.emt == "tav" && !o.stress && !o.contacts))
    throw std::invalid_argument(fmt::format("--stiffness = {}: the contact stiffness k (N/m) must be given and > 0 for --stress, "
                                            "--emt eq74 and --contacts (eq. 11, eq. 74)", o.stiffness));
  io::SnapshotOptions so;
  if (!o.boundary.empty())
    so.boundary = o.boundary == "periodic" ? analysis::Boundary::periodic
                  : o.boundary == "walls"  ? analysis::Boundary::walls
                                           : analysis::Boundary::open;
  if (o.radius > 0) so.radius = o.radius;
  so.walls = o.walls;
  so.default_which = "first";
  run.stage("read_ref");
  const auto ref = io::read_snapshot(o.ref, so);
  so.default_which = "last";
  run.stage("read_cur");
  const auto cur = io::read_snapshot(o.cur, so);
  if (!o.walls.empty() && ref.format != "lammps-dump" && cur.format != "lammps-dump")
    throw std::invalid_argument(fmt::format("--walls {}: the wall file of a LAMMPS dump, and neither --ref nor --cur is one", o.walls));
  if (!ref.warning.empty()) std::cerr << "grainproof analyze: warning: " << ref.warning << "\n";
  if (!cur.warning.empty() && cur.warning != ref.warning) std::cerr << "grainproof analyze: warning: " << cur.warning << "\n";
  const PointSet<double>& R = ref.points;
  const PointSet<double>& C = cur.points;
  if (R.size() != C.size())
    throw std::invalid_argument(fmt::format("--cur {}: {} spheres, the reference has {} (the snapshots must hold the same spheres)",
                                            o.cur, C.size(), R.size()));
  if (!R.id.empty() && R.id != C.id) throw std::invalid_argument("--cur: the sphere ids differ from the reference's");
  // division:D -- the centre sub-cell of Table 14's division D (0..8: the box cut D times per axis), a box
  // selection of the reference snapshot's box.
  const auto sel = [&] {
    if (o.select.rfind("division:", 0) != 0) return analysis::Selection::parse(o.select);
    char* end = nullptr;
    const std::string d = o.select.substr(9);
    const long D = std::strtol(d.c_str(), &end, 10);
    if (d.empty() || *end != '\0' || D < 0 || D > 64)
      throw std::invalid_argument("--select " + o.select + ": division:D needs an integer D in 0..64 (Table 14 uses 0..8)");
    return analysis::division_cell(R, int(D));
  }();
  const auto in_ref = analysis::select(R, sel);
  const auto volume = analysis::selection_volume(R, sel);

  json out;
  out["ref"] = snapshot_json(ref);
  out["cur"] = snapshot_json(cur);
  out["selection"] = o.select;
  std::string text = fmt::format("grainproof analyze: ref {} (snapshot {} of {}, t = {}), cur {} (snapshot {} of {}, t = {}), {} spheres, selection {}\n",
                                 ref.source, ref.index, ref.count, ref.time, cur.source, cur.index, cur.count, cur.time, R.size(), o.select);
  auto wants = [&](const char* s) { return std::find(strains.begin(), strains.end(), s) != strains.end(); };
  const bool need_disp = !strains.empty() || o.explain == "bestfit";
  analysis::DisplacementField<double> disp;
  if (need_disp) {
    run.stage("displacements");
    disp = analysis::displacements(R, C);
  }
  json strain_out = json::object();
  auto add_strain = [&](const std::string& name, const math::Mat3<double>& g, const math::Mat3<double>& s, std::optional<double> V, std::size_t n) {
    analysis::StrainResult<double> r;
    r.name = name;
    r.gradient = g;
    r.symmetric = s;
    r.volume = V;
    r.n_used = n;
    strain_out[name] = analysis::strain_json(r);
    text += fmt::format("\nstrain {} (n_used {}, volume {}):\n  gradient e_ij = du_i/dx_j\n{}  symmetric\n{}", name, n,
                        V ? fmt::format("{:.10g}", *V) : std::string("none"), matrix_text(g), matrix_text(s));
  };
  if (wants("bestfit")) {
    run.stage("bestfit");
    const auto r = analysis::bestfit_translations(R, disp.u, in_ref, volume);
    add_strain("bestfit", r.gradient, r.symmetric, r.volume, r.n_used);
  }
  if (wants("liao") || wants("cambou")) {
    run.stage("contacts_ref");
    const auto net = analysis::find_contacts(R, o.stiffness > 0 ? o.stiffness : 1.0);
    run.stage("liao_cambou");
    // Rotations (eqs. 42-43): each sphere's Q = R_cur R_ref^T from the snapshots' orientations, when both carry
    // them and some angle is nonzero; else none (frictionless spheres: Liao = Cambou, eq. 42 exactly zero).
    const bool rotations = !ref.orientation.empty() && !cur.orientation.empty() &&
                           (ref.orientation_angles || cur.orientation_angles);
    const auto Q = rotations ? analysis::relative_rotations(ref.orientation, cur.orientation)
                             : std::vector<math::Mat3<double>>{};
    const auto cs = analysis::contact_strains(R, net, disp.u, disp.cell_gradient, Q, in_ref, volume);
    if (wants("liao")) add_strain("liao", cs.liao.gradient, cs.liao.symmetric, cs.liao.volume, cs.liao.n_used);
    if (wants("cambou")) add_strain("cambou", cs.cambou.gradient, cs.cambou.symmetric, cs.cambou.volume, cs.cambou.n_used);
    json rot = {{"present", rotations}, {"used", cs.rotations_given}};
    if (rotations) {
      rot["source"] = "orientations (MercuryDPM Euler angles or LAMMPS quaternions) of the reference and current snapshots: Q = R_cur R_ref^T per sphere";
      rot["rotational"] = analysis::strain_json(cs.rotational);
      text += fmt::format("\nrotations: present in the input and used (eqs. 42-43); rotational part e_rot = liao - cambou\n{}",
                          matrix_text(cs.rotational.gradient));
    } else {
      rot["source"] = ref.orientation.empty() || cur.orientation.empty() ? "the input format carries no orientations"
                                                                          : "every orientation angle is zero";
      rot["note"] = "no rotations: frictionless spheres do not rotate, Liao = Cambou and eq. (42)'s rotational part is zero";
    }
    out["rotations"] = rot;
  }
  std::optional<analysis::BagiSystem<double>> bagi;
  if (wants("bagi") || wants("cambou_delaunay") || o.explain == "bagi") {
    run.stage("delaunay");
    bagi.emplace(R, sel);
  }
  if (wants("cambou_delaunay")) {
    run.stage("cambou_delaunay");
    std::vector<std::pair<std::size_t, std::size_t>> e;
    for (const auto& ed : bagi->edges().edges) e.push_back({ed.m, ed.n});
    const auto pairs = analysis::minimum_image_pairs(R, e);
    const auto r = analysis::cambou_pairs(R, pairs, disp.u, disp.cell_gradient, {}, volume);
    add_strain("cambou_delaunay", r.gradient, r.symmetric, r.volume, r.n_used);
  }
  std::optional<tessellation::Displacement<double>> tdisp;
  if (bagi && (wants("bagi") || o.explain == "bagi")) {
    tdisp = bagi->displacement_to(C);
    if (wants("bagi")) {
      run.stage("bagi");
      const auto r = bagi->strain(*tdisp);
      add_strain("bagi", r.gradient, r.symmetric, r.volume, r.n_used);
    }
  }
  std::optional<analysis::SatakeSystem<double>> satake;
  if (wants("satake") || o.explain == "satake") {
    run.stage("regular");
    satake.emplace(R, sel);
    if (wants("satake")) {
      run.stage("satake");
      const auto r = satake->strain(satake->displacement_to(C));
      add_strain("satake", r.gradient, r.symmetric, r.volume, r.n_used);
    }
  }
  if (!strains.empty()) out["strain"] = strain_out;
  if (!o.vtk.empty()) {
    // Per-particle strains (lib/analysis/particle_strain.hpp) at the current positions, for ParaView: one
    // tessellation of the reference; spheres outside the selection's cells carry NAME_valid = 0.
    run.stage("particle_strain");
    const analysis::ParticleStrainSystem<double> ps(R, sel);
    const auto u = ps.displacement_to(C);
    io::VtkParticles vp;
    io::VtkField id{"id", 1, {}, true}, radius{"radius", 1, {}, false}, disp{"displacement", 3, {}, false};
    for (std::size_t i = 0; i < C.size(); ++i) {
      vp.points.push_back({C.position[i][0], C.position[i][1], C.position[i][2]});
      id.values.push_back(static_cast<double>(analysis::sphere_id(C, i)));
      radius.values.push_back(C.radius[i]);
      for (std::size_t k = 0; k < 3; ++k) disp.values.push_back(u.u[i][k]);
    }
    vp.point_data = {id, radius, disp};
    const auto bagi_p = ps.bagi_strain(u), best_p = ps.best_fit_strain(u);
    io::add_vtk_strain(vp.point_data, bagi_p);
    io::add_vtk_strain(vp.point_data, best_p);
    std::ostringstream os;
    io::write_vtu(os, vp);
    io::write_file_atomically(o.vtk, os.str());
    out["vtk"] = {{"file", o.vtk}, {"spheres", C.size()}, {"bagi_valid", bagi_p.valid_count()}, {"best_fit_valid", best_p.valid_count()}};
    text += fmt::format("\nVTK particles with displacement, bagi_strain and best_fit_strain (per sphere): {} ({} of {} spheres "
                        "computable for bagi, {} for best_fit)\n", o.vtk, bagi_p.valid_count(), C.size(), best_p.valid_count());
  }

  if (o.stress || want_emt || o.contacts) {
    run.stage("contacts_cur");
    const auto net = analysis::find_contacts(C, o.stiffness > 0 ? o.stiffness : 1.0);
    const auto in_cur = analysis::select(C, sel);
    const auto Vc = analysis::selection_volume(C, sel);
    if ((o.stress || want_emt) && !Vc)
      throw std::invalid_argument("--select " + o.select + ": a centre:N selection has no volume of its own; use box:... or all for --stress/--emt");
    if (o.stress) {
      run.stage("stress");
      const auto s = sel.kind == analysis::Selection::Kind::all ? analysis::stress(net, *Vc) : analysis::stress(C, net, in_cur, *Vc);
      out["stress"] = analysis::matrix_json(s);
      text += fmt::format("\nstress (eq. 11, tension positive, Pa), current snapshot, V = {:.10g}:\n{}", *Vc, matrix_text(s));
    }
    if (want_emt) {
      run.stage("emt");
      const auto conv = o.emt == "tav" ? analysis::EmtConvention::tav : analysis::EmtConvention::canonical;
      const auto e = analysis::emt_static(net, *Vc, conv, sel.kind == analysis::Selection::Kind::all ? std::vector<char>{} : in_cur);
      out["emt"] = analysis::emt_json(e, conv);
      if (!o.density_correction.empty()) {
        // sec. 5.2.4, ch. 7: C phi_reference / phi_measured, phi_measured the exact volume fraction of the EMT's
        // region (the selection's box, else the packing's box); phi_reference a number or "hcp" = pi/(3 sqrt 2).
        double phi_ref = M_PI / (3 * std::sqrt(2.0));
        if (o.density_correction != "hcp") {
          char* end = nullptr;
          phi_ref = std::strtod(o.density_correction.c_str(), &end);
          if (end == o.density_correction.c_str() || *end != '\0')
            throw std::invalid_argument("--density-correction " + o.density_correction + ": must be hcp or a volume fraction in (0, 1]");
        }
        analysis::AlignedBox<double> region = analysis::packing_box(C);
        if (sel.kind == analysis::Selection::Kind::box)
          for (std::size_t k = 0; k < 3; ++k) region.low[k] = sel.box[2 * k], region.high[k] = sel.box[2 * k + 1];
        const auto vf = analysis::volume_fraction(C, region);
        const auto Cc = analysis::density_corrected(e.C, vf.fraction, phi_ref);
        out["emt"]["density_corrected"] = {{"phi_measured", vf.fraction}, {"phi_reference", phi_ref},
                                           {"C", analysis::matrix_json(Cc)}};
        text += fmt::format("density-corrected (x {:.10g} / {:.10g}, sec. 5.2.4):\n", phi_ref, vf.fraction);
        for (std::size_t i = 0; i < 6; ++i) {
          text += "   ";
          for (std::size_t j = 0; j < 6; ++j) text += fmt::format(" {:>12.5e}", Cc(i, j));
          text += "\n";
        }
      }
      text += fmt::format("\nEMT ({}), Voigt 11,22,33,23,13,12, current snapshot:\n", o.emt == "tav" ? "eq. 147, TAV" : "eq. 74");
      for (std::size_t i = 0; i < 6; ++i) {
        text += "   ";
        for (std::size_t j = 0; j < 6; ++j) text += fmt::format(" {:>12.5e}", e.C(i, j));
        text += "\n";
      }
    }
    if (o.contacts) {
      run.stage("contact_check");
      const auto chk = analysis::check_hcp_network(C, net);
      out["contacts"] = {{"count", net.contacts.size()},
                         {"spheres", chk.spheres},
                         {"spheres_with_12", chk.spheres_with_12},
                         {"largest_normal_deviation", chk.largest_deviation},
                         {"worst_sphere", analysis::sphere_id(C, chk.worst_sphere)},
                         {"worst_other", chk.worst_other_id},
                         {"overlap", {{"min", chk.overlap_min}, {"max", chk.overlap_max}, {"mean", chk.overlap_mean}}}};
      text += fmt::format("\ncontacts (current snapshot): {} contacts, {} of {} spheres with 12, largest normal deviation from the exact "
                          "HCP {:.3e} (sphere {}, neighbour {}), overlap min {:.6e} max {:.6e} mean {:.6e}\n",
                          net.contacts.size(), chk.spheres_with_12, chk.spheres, chk.largest_deviation,
                          analysis::sphere_id(C, chk.worst_sphere), chk.worst_other_id, chk.overlap_min, chk.overlap_max, chk.overlap_mean);
      if (o.sphere > 0) text += "\n" + analysis::contact_listing_markdown(analysis::contact_listing(C, net, analysis::sphere_index(C, o.sphere)));
    }
  }
  if (!o.volume_fraction.empty()) {
    run.stage("volume_fraction");
    const auto b = parse_box(o.volume_fraction, "--volume-fraction");
    analysis::AlignedBox<double> box;
    for (std::size_t k = 0; k < 3; ++k) box.low[k] = b[2 * k], box.high[k] = b[2 * k + 1];
    analysis::VolumeFractionOptions vo;
    vo.subtract_lenses = o.subtract_lenses;
    const auto vf = analysis::volume_fraction(C, box, vo);
    out["volume_fraction"] = {{"fraction", vf.fraction}, {"box_volume", vf.box_volume}, {"solid_volume", vf.solid_volume},
                              {"lens_volume", vf.lens_volume}, {"lenses_subtracted", o.subtract_lenses},
                              {"spheres", vf.spheres}, {"error_bound", vf.error_bound}, {"whole", vf.whole}, {"cut", vf.cut}};
    text += fmt::format("\nvolume fraction of box {} (exact sphere-box volumes, current snapshot): {:.15g} (+- {:.1e}), {:.6g} spheres\n",
                        o.volume_fraction, vf.fraction, vf.error_bound, vf.spheres);
  }
  if (!o.moving_average.empty()) {
    // sec. 4.4.2, Table 7: the 3 x 3 x 3 centre cell shifted along DIR in K steps (DIR[:K], K = 11 by default).
    run.stage("moving_average");
    analysis::MovingAverageOptions mo;
    mo.fraction.subtract_lenses = o.subtract_lenses;
    const auto colon = o.moving_average.find(':');
    mo.direction = analysis::parse_shift_direction(o.moving_average.substr(0, colon));
    if (colon != std::string::npos) {
      char* end = nullptr;
      const std::string k = o.moving_average.substr(colon + 1);
      const long K = std::strtol(k.c_str(), &end, 10);
      if (k.empty() || *end != '\0' || K < 1 || K > 10000)
        throw std::invalid_argument("--moving-average " + o.moving_average + ": K must be an integer in 1..10000 (Table 7: 11)");
      mo.samples = int(K);
    }
    const auto ma = analysis::moving_average(C, mo);
    json f = json::array();
    for (const auto& v : ma.samples) f.push_back(v.fraction);
    out["moving_average"] = {{"direction", analysis::shift_direction_name(mo.direction)}, {"samples", mo.samples},
                             {"average", ma.average}, {"error_bound", ma.error_bound}, {"fractions", f}};
    text += fmt::format("\nmoving average (sec. 4.4.2), centre cell of 3 x 3 x 3 shifted {} in {} steps: {:.15g} (+- {:.1e})\n",
                        analysis::shift_direction_name(mo.direction), mo.samples, ma.average, ma.error_bound);
  }
  std::string explanation;
  if (!o.explain.empty()) {
    run.stage("explain_" + o.explain);
    long m = 0, n = 0;
    if (o.explain != "bestfit") {
      const auto v = split_list(o.edge, '-');
      char* e1 = nullptr;
      char* e2 = nullptr;
      if (v.size() == 2) m = std::strtol(v[0].c_str(), &e1, 10), n = std::strtol(v[1].c_str(), &e2, 10);
      if (v.size() != 2 || *e1 != '\0' || *e2 != '\0' || m <= 0 || n <= 0 || m == n)
        throw std::invalid_argument("--edge = \"" + o.edge + "\": must be M-N, two different sphere ids, e.g. 445-545");
    }
    if (o.explain == "bagi") explanation = analysis::explain_bagi_edge(*bagi, R, *tdisp, m, n, o.split);
    else if (o.explain == "satake") explanation = analysis::explain_satake_edge(*satake, R, satake->displacement_to(C), m, n);
    else explanation = analysis::explain_bestfit_sphere(R, disp.u, in_ref, o.sphere);
    out["explain"] = explanation;
  }
  out["stages"] = run.stages;
  if (o.json_out) std::cout << out.dump(1) << "\n";
  else if (!explanation.empty()) std::cout << explanation;
  else std::cout << text;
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
      "(--log-stages lists the stages). Strain gradients are e_ij = du_i/dx_j; the symmetric part is the strain. Exit 0 ok, "
      "1 failed, 2 bad usage or input.");
  cmd->add_option("--ref", o->ref, "reference snapshot (PATH[:WHICH])")->required();
  cmd->add_option("--cur", o->cur, "current snapshot (PATH[:WHICH])")->required();
  cmd->add_option("--select", o->select,
                  "all | center:N | box:x0,x1,y0,y1,z0,z1 | division:D (Table 14's centre sub-cell of the box cut D times per "
                  "axis) -- spheres, cells and contacts used");
  cmd->add_option("--strain", o->strain,
                  "comma list of bestfit (eqs. 30-33), liao (eq. 39), cambou (eq. 40), cambou_delaunay (eq. 41), bagi (eqs. 12-21, "
                  "Delaunay space cells), satake (eqs. 44-56, power diagram), or all");
  cmd->add_flag("--stress", o->stress, "average stress of the current snapshot, eq. (11), tension positive (needs --stiffness)");
  cmd->add_option("--emt", o->emt, "static EMT of the current snapshot: eq74 (eq. 74, needs --stiffness) or tav (eq. 147, C/(2k))")
      ->check(CLI::IsMember({"eq74", "tav"}))
      ->expected(0, 1)
      ->default_str("eq74");
  cmd->add_option("--volume-fraction", o->volume_fraction, "x0,x1,y0,y1,z0,z1: exact volume fraction of that box (current snapshot)");
  cmd->add_option("--moving-average", o->moving_average,
                  "DIR[:K]: moving-average volume fraction (sec. 4.4.2, Table 7), the 3x3x3 centre cell shifted along x, y, z "
                  "or diagonal in K steps (default 11), current snapshot");
  cmd->add_flag("--subtract-lenses", o->subtract_lenses,
                "--volume-fraction / --moving-average: subtract the overlap lenses of touching spheres inside the box");
  cmd->add_option("--density-correction", o->density_correction,
                  "with --emt: also C phi_ref / phi_measured (sec. 5.2.4), phi_measured the exact volume fraction of the "
                  "selection's box (else the packing's); phi_ref a number or hcp (pi/(3 sqrt2))");
  cmd->add_flag("--contacts", o->contacts, "contact network of the current snapshot against the exact HCP (sec. 5.2.2; with --sphere: Table 9/11/12 listing)");
  cmd->add_option("--stiffness", o->stiffness, "contact stiffness k, N/m (forces k delta)");
  cmd->add_option("--explain", o->explain, "worked computation in Markdown: bagi or satake (--edge M-N), bestfit (--sphere ID)")
      ->check(CLI::IsMember({"bagi", "satake", "bestfit"}));
  cmd->add_option("--edge", o->edge, "edge M-N (sphere ids) for --explain bagi|satake");
  cmd->add_option("--sphere", o->sphere, "sphere id for --explain bestfit or --contacts");
  cmd->add_option("--split", o->split,
                  "octahedron split for Bagi's exact print: cgal (the tessellation's) or thesis (Fig. 36, Table 16), or "
                  "upper:U,lower:L (theory/hcp/space_cells.hpp)");
  cmd->add_option("--boundary", o->boundary, "override the snapshots' boundary: periodic | walls | open")
      ->check(CLI::IsMember({"periodic", "walls", "open"}));
  cmd->add_option("--radius", o->radius, "sphere radius for a LAMMPS dump without a radius column");
  cmd->add_option("--walls", o->walls,
                  "wall file of a LAMMPS wall dump (default: grainproof.walls beside the dump, if present): each snapshot's "
                  "walls are its TIMESTEP's line, as in import lammps");
  cmd->add_option("--vtk", o->vtk,
                  "FILE.vtu: the spheres at their current positions with displacement and the per-particle strains bagi_strain, "
                  "best_fit_strain (9 components) and their NAME_valid flags, for ParaView");
  cmd->add_flag("--json", o->json_out, "print one JSON object (strain.<name>{gradient, symmetric, volume, n_used}, stress, emt, ...)");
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
    } catch (const std::exception& e) {
      std::cerr << "grainproof analyze: " << e.what() << "\n";
      set_exit_code(exit_failed);
    }
  });
}

}  // namespace grainproof::cli
