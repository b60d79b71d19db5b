// reports/lammps-crosscheck: grainproof and LAMMPS side by side on the same scene (studies/lammps_crosscheck).
#include <filesystem>

#include "lib/report/builder.hpp"
#include "lib/report/number_format.hpp"
#include "lib/report/study_pages.hpp"

namespace grainproof::report {

using nlohmann::json;

namespace {

const char* const axes = "xyz";
std::string sigma(int i) { return std::string("sigma_") + axes[i] + axes[i]; }
double d(const json& j) { return j.get<double>(); }
std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// The wall compression of check_lammps.py walls: a heading, a paragraph, the table and the closing paragraph.
void walls_section(ReportBuilder& r, const json& w) {
  const json &g = w["grainproof"], &lm = w["lammps"], &df = w["diff"];
  std::string sets;
  bool quick = false;
  for (const auto& x : w["set"]) {
    const std::string s = x.get<std::string>();
    sets += (sets.empty() ? "`" : ", `") + s + "`";
    quick = quick || s.rfind("packing.n=", 0) == 0;
  }
  if (sets.empty()) sets = "none";
  const std::string test = quick ? "lammps.walls_quick" : "lammps.walls";
  const std::string size = quick ? ", the size of verify/cases/table23_W_quick_x" : ", the thesis' size";
  const std::string scene = w["scene"].get<std::string>(), N = std::to_string(w["N"].get<long long>());
  r.heading(1, "Wall compression (" + stem(scene) + ", " + N + " spheres)");
  r.paragraph("`ctest -R " + test + "` (tests/lammps/check_lammps.py walls): `" + std::filesystem::path(scene).filename().string() +
              "` with " + sets + " (" + N + " spheres between six walls" + size + "), " + std::to_string(w["steps"].get<long long>()) +
              " steps of dt = " + fmt("%.6e", d(w["dt"])) + " s each, relaxed until t0 = " + fmt("%.6e", d(w["relaxed_at"])) +
              " s in both engines. LAMMPS (" + w["lammps_version"].get<std::string>() + ", `mpirun -np " +
              std::to_string(w["np"].get<int>()) +
              "`): fix wall/gran for the fixed walls, fix wall/gran/region on a plane region moved by the eq. 119 variable for x+; "
              "the deck's `fix print` writes the walls and their forces at every dump step to grainproof.walls, which "
              "`grainproof import lammps` puts into the run directory as our own wall runs record their walls.");
  std::vector<std::vector<std::string>> rows;
  const char* walls[] = {"x+", "y+", "z+"};
  for (const char* k : walls) {
    const double po = d(g["walls"][k]["position"]), pl = d(lm["walls"][k]["position"]);
    rows.push_back({std::string("final wall ") + k + " (m)", repr(po), repr(pl), fmt("%+.1e", pl - po)});
  }
  for (int i = 0; i < 3; ++i) {
    const double fo = d(g["walls"][walls[i]]["force"][i]), fl = d(lm["walls"][walls[i]]["force"][i]);
    rows.push_back({std::string("final force on wall ") + walls[i] + " (N)", fmt("%.12e", fo), fmt("%.12e", fl), fmt("%+.1e", fl - fo)});
  }
  for (int i = 0; i < 3; ++i) {
    const double so = d(g["stress"][i][i]), sl = d(lm["stress"][i][i]);
    rows.push_back({"final " + sigma(i) + " (Pa, wall volume)", fmt("%.10e", so), fmt("%.10e", sl),
                    fmt("%+.2e", sl - so) + " (" + fmt("%+.1e", (sl - so) / std::abs(d(g["stress"][0][0]))) + " of sigma_xx)"});
  }
  const double io = d(g["imposed"][0]), il = d(lm["imposed"][0]);
  rows.push_back({"imposed strain (x+ wall / wall distance)", repr(io), repr(il), fmt("%+.1e", il - io)});
  for (const char* s : {"bagi", "bestfit", "satake"}) {
    const double eo = d(g["strain"][s][0][0]), el = d(lm["strain"][s][0][0]);
    rows.push_back({std::string(s) + " e_xx (first -> last)", fmt("%.12e", eo), fmt("%.12e", el), fmt("%+.1e", el - eo)});
  }
  r.table({"quantity", "grainproof", "LAMMPS", "LAMMPS - grainproof"}, rows);
  r.paragraph(
      "Wall positions at all snapshots: " + fmt("%.0f", d(df["wall_position_ulp"])) +
      " ulp apart (both integrate eq. 119 from the same t0). Wall forces after the relaxation: at most " +
      fmt("%.2e", d(df["wall_force_series_N"])) + " N apart during the loading, below the bound " +
      fmt("%.2e", d(df["wall_force_series_tol_N"])) +
      " N = N (gamma_b + gamma0) dt a_max / 2 of the engines' different damper velocities (LAMMPS the half step, ours the predicted "
      "v(t+dt); first order in dt: halved with dt/2 and dt/4 on the 48-sphere scene); at rest, " +
      fmt("%.1e", d(df["wall_force_final"])) +
      " of the largest wall force, round-off. Bagi and Satake over all spheres next to walls are not the imposed strain (the wall "
      "effect of Table 23, verify/cases/table23_W_quick_x); the two engines agree on them as on the stress, because both end at the "
      "same static equilibrium.");
}

void results_section(ReportBuilder& r, const json& rt) {
  const json &g = rt["grainproof"], &lm = rt["lammps"];
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < 3; ++i) {
    const double so = d(g["stress"][i][i]), sl = d(lm["stress"][i][i]);
    rows.push_back({"final " + sigma(i) + " (Pa)", fmt("%.8e", so), fmt("%.8e", sl),
                    fmt("%+.3e", sl - so) + " (" + fmt("%+.1e", (sl - so) / std::abs(d(g["stress"][0][0]))) + " of sigma_xx)", ""});
  }
  for (int c = 0; c < 3; ++c) {
    const double bo = d(g["slopes_kl"][c]), bl = d(lm["slopes_kl"][c]), t = d(rt["theory_relaxed_kl"][c]);
    rows.push_back({"slope d " + sigma(c) + " / d eps_xx (k/l)", fmt("%.6f", bo) + " ± " + fmt("%.1e", d(g["slopes_se_kl"][c])),
                    fmt("%.6f", bl) + " ± " + fmt("%.1e", d(lm["slopes_se_kl"][c])), fmt("%+.2e", bl - bo),
                    "relaxed " + fmt("%.6f", t) + " (affine " + fmt("%.6f", d(rt["theory_affine_kl"][c])) + "); grainproof " +
                        fmt("%+.2e", bo / t - 1) + ", LAMMPS " + fmt("%+.2e", bl / t - 1)});
  }
  const double io = d(g["imposed_xx"]), il = d(lm["imposed_xx"]);
  rows.push_back({"imposed box strain eps_xx", fmt("%.15e", io), fmt("%.15e", il), fmt("%+.1e", il - io), ""});
  for (const char* s : {"bagi", "bestfit", "satake"}) {
    const double eo = d(g["strain_xx"][s]), el = d(lm["strain_xx"][s]);
    rows.push_back({std::string(s) + " e_xx (first -> last)", fmt("%.12e", eo), fmt("%.12e", el), fmt("%+.1e", el - eo),
                    "= box strain (" + fmt("%+.1e", eo / io - 1) + " / " + fmt("%+.1e", el / il - 1) + ")"});
  }
  r.heading(1, "Results");
  r.table({"quantity", "grainproof", "LAMMPS", "LAMMPS - grainproof", "theory"}, rows);
  r.paragraph(
      "Deviations and where they come from: the two engines integrate the same equations with the same dt, "
      "so the final state agrees to the residual oscillation of the dynamics. What differs: LAMMPS damps with "
      "the half-step velocity (ours with the predicted v(t+dt)); LAMMPS moves its box at the end of a step and "
      "symmetrically about its center (a rigid translation of every sphere by half the box change, which no "
      "stress or strain sees); LAMMPS remaps positions in its own lamda coordinates. The slopes agree with "
      "the relaxed theory (the B layers shift internally) in both engines, not with the affine eq. 79.");
}

void speed_section(ReportBuilder& r, const json& rt, const std::optional<SerialPair>& serial) {
  const json &g = rt["grainproof"], &lm = rt["lammps"];
  const double work = d(rt["N"]) * d(rt["steps"]);
  const double pss_g = work / d(g["engine_wall_s"]), pss_l = work / d(lm["loop_s"]);
  const int np = rt["np"].get<int>();
  r.heading(1, "Speed (particle-steps per second, this machine)");
  std::vector<std::vector<std::string>> rows{
      {"grainproof (double)", "1", fmt("%.2f", d(g["engine_wall_s"])), fmt("%.3e", pss_g), fmt("%.3e", pss_g)},
      {"LAMMPS gran/hooke", std::to_string(np) + " (MPI)", fmt("%.2f", d(lm["loop_s"])), fmt("%.3e", pss_l), fmt("%.3e", pss_l / np)}};
  if (serial) {
    const double l1 = serial->lammps_loop_s, o1 = serial->grainproof_wall_s;
    rows.push_back({"LAMMPS gran/hooke, serial (same deck)", "1", fmt("%.2f", l1), fmt("%.3e", work / l1), fmt("%.3e", work / l1)});
    rows.push_back({"grainproof (double), right after", "1", fmt("%.2f", o1), fmt("%.3e", work / o1), fmt("%.3e", work / o1)});
  }
  r.table({"engine", "processes", "time of the time loop (s)", "particle-steps/s", "per process"}, rows);
  if (serial && serial->loads.size() >= 3)
    r.paragraph("The serial pair ran one after the other in one shell (LAMMPS first), load average " + fmt("%.1f", serial->loads[0]) +
                " / " + fmt("%.1f", serial->loads[1]) + " / " + fmt("%.1f", serial->loads[2]) + " before / between / after: grainproof " +
                fmt("%.2f", serial->lammps_loop_s / serial->grainproof_wall_s) + "x the serial LAMMPS rate.");
  r.paragraph("One run of each, one after the other (grainproof first), load average " + fmt("%.1f", d(rt["load_before"])) +
              " before and " + fmt("%.1f", d(rt["load_after"])) +
              " after (other engineers' builds share the 2 cores, so both are below their quiet-machine "
              "speed and the ratio is the informative number). grainproof: the engine's wall_seconds of summary.json "
              "(run loop with its outputs); LAMMPS: the 'Loop time' of log.lammps (summed over its runs), the same work. "
              "MPI on 2 cores that are already oversubscribed loses most of its time waiting (the 2-process LAMMPS rate is far "
              "below its serial rate here), so the serial rows are the fair comparison; the quiet-machine one is "
              "bench/README.md (bench/lammps_peer.sh: grainproof 3.3-4.1x serial LAMMPS).");
}

}  // namespace

Page lammps_crosscheck_page(const json& rt, const std::optional<SerialPair>& serial, const std::vector<json>& walls) {
  Page out;
  out.title = "LAMMPS cross-check: periodic HCP of 1000 spheres compressed along x (P_1000_x)";
  if (!walls.empty()) out.title += ", and wall compressions (W_900_x)";
  ReportBuilder r(out.title);
  const double ts = rt.value("time_scale", 1.0);
  const std::string clock = ts == 1.0 ? ""
                                      : " on a clock " + fmt("%g", 1 / ts) + "x faster (`--time-scale " + fmt("%g", ts) +
                                            "`: period, duration and output interval times " + fmt("%g", ts) +
                                            ", the same amplitude and strain; the `lammps.round_trip_quick` test)";
  r.paragraph(
      "Generated by `grainproof report` from the result of `ctest -R lammps.round_trip` (kept in "
      "reports/data/lammps-crosscheck/ by studies/lammps_crosscheck) "
      "(tests/lammps/check_lammps.py): `grainproof run scenes/table23/P_1000_x.toml`" +
      clock + ", then `grainproof export lammps` of the same scene run with `mpirun -np " + std::to_string(rt["np"].get<int>()) +
      " lmp` (LAMMPS " + rt["lammps"]["version"].get<std::string>() +
      "), its dump imported with `grainproof import lammps` and both analysed by the same `grainproof analyze` "
      "(stress of eq. 11 from the positions with the elastic forces k delta, strains, slopes). Same scene, same dt = " +
      fmt("%.6e", d(rt["dt"])) + " s (t_c/50, eq. 117), " + std::to_string(rt["steps"].get<long long>()) + " steps each.");
  results_section(r, rt);
  for (const auto& w : walls) walls_section(r, w);
  speed_section(r, rt, serial);
  out.markdown = r.markdown();
  out.latex = r.latex();
  return out;
}

}  // namespace grainproof::report
