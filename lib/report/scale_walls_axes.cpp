// reports/scale-walls: why the axes differ (the walls each layer touches, eqs. 131-141; a 1-D wall model) and the cost.
#include <algorithm>
#include <cmath>

#include "lib/report/number_format.hpp"
#include "lib/report/scale_walls_sections.hpp"

namespace grainproof::report::scale {

namespace {
std::string pct(double x) { return percent(x, 2); }

// The axes side by side at each size that all measured axes have (empty if fewer than two axes).
void axis_comparison(ReportBuilder& r, const Data& d) {
  if (d.axes.size() < 2) return;
  std::vector<int> ns;
  for (const auto& w : d.rows.at(d.axes[0])) {
    bool all = true;
    for (const auto& ax : d.axes)
      all = all && std::any_of(d.rows.at(ax).begin(), d.rows.at(ax).end(), [&](const Row& s) { return s.n == w.n; });
    if (all) ns.push_back(w.n);
  }
  if (ns.empty()) return;
  auto dev = [&](const std::string& ax, int n) {
    for (const auto& w : d.rows.at(ax))
      if (w.n == n) return w.dev;
    return std::nan("");
  };
  std::vector<std::string> head{"n"};
  for (const auto& ax : d.axes) head.push_back("dev " + ax);
  for (const auto& ax : d.axes)
    if (ax != "x") head.push_back(ax + "/x");
  std::vector<std::vector<std::string>> t;
  for (int n : ns) {
    std::vector<std::string> row{std::to_string(n)};
    for (const auto& ax : d.axes) row.push_back(pct(dev(ax, n)));
    for (const auto& ax : d.axes)
      if (ax != "x") row.push_back(fmt("%.2f", dev(ax, n) / dev("x", n)));
    t.push_back(row);
  }
  r.paragraph("Deviations side by side (and as a fraction of x's):");
  r.table(head, t);
}

void wall_model(ReportBuilder& r, const Data& d) {
  const Study& st = d.st;
  const double l = st.branch();
  r.paragraph(
      "A 1-D model for every axis: the lattice (C_aa of the theory) between the outermost center planes, "
      "L_a - 2(a - delta), in series with the two walls' contacts, N_w springs k_w over the wall area A each; "
      "C_aa(walls)/C_aa = L_a / (L_a - 2(a - delta) + C_aa A (1/N_w- + 1/N_w+)/k_w). The wall is a thin soft "
      "layer whose extra thickness is set by the contacts per wall area (eqs. 131-141, counted per wall):");
  const auto& big = st.sizes.back();
  const auto L = wall_lengths(st, big[0], big[1], big[2]);
  const auto cnt = wall_contacts(big[0], big[1], big[2]);
  std::vector<std::vector<std::string>> t;
  for (int ia = 0; ia < 3; ++ia) {
    const double area = L[(ia + 1) % 3] * L[(ia + 2) % 3];
    const double rho0 = static_cast<double>(cnt[2 * ia]) * l * l / area, rho1 = static_cast<double>(cnt[2 * ia + 1]) * l * l / area;
    const double ck = d.rel_ii(ia), extra = ck * (1 / rho0 + 1 / rho1) - 2 * (st.radius - st.overlap) / l;
    t.push_back({all_axes[ia], fmt("%.3f", rho0) + ", " + fmt("%.3f", rho1), fmt("%.4f", ck), fmt("%.2f", extra)});
  }
  r.table({"axis", "wall contacts per l^2 of wall (a-, a+), n = " + std::to_string(big[0]), "lattice C_aa l/k",
           "extra thickness 2 C_aa/(k rho_w) - 2(a - delta), in l"},
          t);
  std::map<std::string, double> mdev, dd;
  for (int ia = 0; ia < 3; ++ia) mdev[all_axes[ia]] = wall_series_model(st, big[0], big[1], big[2], ia, d.rel_ii(ia));
  auto order = [](std::map<std::string, double> v) {
    std::vector<std::string> o = all_axes;
    std::stable_sort(o.begin(), o.end(), [&](const std::string& a, const std::string& b) { return v[a] < v[b]; });
    return o;
  };
  const auto morder = order(mdev);
  std::vector<int> common;
  for (const auto& sz : st.sizes) {
    bool all = true;
    for (const auto& ax : all_axes)
      all = all && d.rows.count(ax) && std::any_of(d.rows.at(ax).begin(), d.rows.at(ax).end(), [&](const Row& w) { return w.n == sz[0]; });
    if (all) common.push_back(sz[0]);
  }
  std::string verdict;
  if (!common.empty()) {
    for (const auto& ax : all_axes)
      for (const auto& w : d.rows.at(ax))
        if (w.n == common.back()) dd[ax] = w.dev;
    const auto dorder = order(dd);
    const std::string nn = "n = " + std::to_string(common.back());
    verdict = morder == dorder
                  ? "the model orders the deficits as the runs do (" + join(morder, ", ") + " from the largest, " + nn + ")"
                  : "the model orders the deficits " + join(morder, ", ") + ", the runs " + join(dorder, ", ") + " (" + nn + ")";
  } else {
    verdict = "the model orders the deficits " + join(morder, ", ") + " from the largest";
  }
  r.paragraph(
      "The z walls hold every sphere of a layer, the x walls half the rows, the y walls the A layers only; with "
      "the lengths L_x = n l, L_y ~ 0.87 n l, L_z ~ 0.82 n l " +
      verdict +
      ". The static solve with stiff walls (k_w = 1e3 k) takes the wall contacts' compliance out; the rest is the load "
      "spreading from the contacts into the lattice and the lattice cut by the side walls:");
  std::vector<std::vector<std::string>> m;
  for (const auto& w : d.all) {
    const StaticRow *s1 = d.stat(w, 1.0), *sw = d.stat(w, st.stiff_wall);
    const double m1 = wall_series_model(st, w.n, w.p, w.q, w.ia, d.rel_ii(w.ia)),
                 m2 = wall_series_model(st, w.n, w.p, w.q, w.ia, d.rel_ii(w.ia), st.stiff_wall);
    m.push_back({w.axis, std::to_string(w.N), pct(w.dev), s1 ? pct(s1->dev) : "-", pct(m1), sw ? pct(sw->dev) : "-", pct(m2),
                 s1 ? pct(s1->dev - m1) : "-"});
  }
  r.table({"axis", "N", "DEM dev", "static", "series model, k_w = k", "static, stiff walls", "series model, stiff walls",
           "static - model (k_w = k)"},
          m);
}
}  // namespace

void axes_section(ReportBuilder& r, const Data& d) {
  r.heading(1, "Why the axes differ: which walls the layers touch (eqs. 131-141)");
  r.paragraph(
      "With l = 2a - delta, every sphere whose center is a - delta from a wall touches it with the lattice overlap "
      "delta; one row spacing (or more) away, it does not touch it.");
  r.bullets(
      {"x (eqs. 131, 132, 138): in every layer the rows alternate n and n - 1 spheres; the n-rows end a - delta from "
       "both x walls, the (n - 1)-rows half a spacing l/2 short of both. Half the rows of every layer, A and B, carry "
       "the x load into the walls; the other half end free.",
       "y (eqs. 133-135, 139): the A layers' first and last rows are a - delta from the y walls; the B layers are "
       "shifted l/(2 sqrt3) in y and have one row less, so their first row is l/(2 sqrt3) and their last row (eq. 135) "
       "l/sqrt3 short of the walls. Only the A layers, half the layers, touch the y walls: the same half-short "
       "boundary as along x, with layers instead of rows; the B layers hand their y load to the A layers through "
       "the layer contacts only.",
       "z (eqs. 136, 137, 140): the bottom A layer and the top B layer are complete and every sphere of them is "
       "a - delta from its wall. Nothing ends short; the boundary is softer because a sphere there has one wall "
       "contact (normal along z, stiffness k) where the lattice has three contacts to the next layer (z stiffness "
       "3 k n_z^2 = 2k, n_z^2 = 2/3), and because the x and y walls cut the lattice at the sides (the B spheres at "
       "the ends of their n-rows lack one of the three neighbours below and above them)."});
  axis_comparison(r, d);
  wall_model(r, d);
}

}  // namespace grainproof::report::scale
