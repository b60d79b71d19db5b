#include "lib/io/run_scene.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/dem/engine.hpp"
#include "lib/dem/serialize.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/vtk.hpp"
#include "lib/io/vtk_strain.hpp"
#include "lib/validation/engine_points.hpp"

namespace grainproof::io {

namespace {

using nlohmann::json;
using dem::to_double;

constexpr char kMagic[8] = {'G', 'P', 'R', 'U', 'N', '0', '0', '3'};  // 003: + the relaxed strain reference
constexpr char kMagic002[8] = {'G', 'P', 'R', 'U', 'N', '0', '0', '2'};  // 002: + the VTK file list (still read)

using dem::serialize::read_scalar;  // lib/dem/serialize.hpp: the encoding of the engine's own checkpoint
using dem::serialize::write_scalar;

std::int64_t steps_for(double seconds, double dt) { return std::llround(seconds / dt); }

template <class T>
class Runner {
 public:
  Runner(const Scene& sc, const RunOptions& opt) : sc_(sc), opt_(opt) {
    dem::SystemSpec spec = sc.system;
    loads_ = spec.loads;
    if (sc.relax.enabled) spec.loads.clear();  // loads start after the relaxation
    engine_ = std::make_unique<dem::Engine<T>>(std::move(spec));
    dt_ = to_double(engine_->dt());
    every_ = sc.output.every > 0 ? std::max<std::int64_t>(1, steps_for(sc.output.every, dt_)) : 0;
    ckpt_ = opt.checkpoint_every > 0 ? std::max<std::int64_t>(1, steps_for(opt.checkpoint_every, dt_)) : 0;
    relax_check_ = sc.relax.check_every > 0 ? std::max<std::int64_t>(1, steps_for(sc.relax.check_every, dt_)) : 100;
    relax_limit_ = steps_for(sc.relax.time_limit, dt_);
    run_steps_ = steps_for(sc.duration, dt_);
    phase_run_ = !sc.relax.enabled;
    const std::string stem = (std::filesystem::path(opt.out_dir) / sc.output.name).string();
    for (const char* f : {"ene", "fstat", "data"})
      if (sc.output.writes(f)) files_.emplace(f, GrowingFile(stem + "." + f));
    // Per-particle strain in the .vtu only when asked, against a reference tessellated once. "initial": the
    // state at t = 0 (the first output, the state the "displacement" field counts from); a resumed run rebuilds
    // it from the same spec. "relaxed": the state at the end of [relax] (where the loads start), made when the
    // relaxation ends (set_relaxed_reference); a checkpoint after that stores its points.
    const bool strain = sc.output.writes("vtk") && !sc.output.vtk_strain.empty();
    strain_relaxed_ = strain && sc.output.vtk_strain_reference == "relaxed";
    if (strain_relaxed_ && !sc.relax.enabled)  // the parser says so too; a scene built in code may not
      throw std::invalid_argument("output.vtk_strain_reference = \"relaxed\": needs a [relax] table (the reference is the state at the end of the relaxation)");
    if (strain && !strain_relaxed_) strain_ref_.emplace(validation::engine_points(*engine_));
  }

  RunResult run() {
    std::filesystem::create_directories(opt_.out_dir);
    const auto t0 = std::chrono::steady_clock::now();
    if (opt_.resume) {
      resume();
    } else {
      std::filesystem::remove(checkpoint_path());
      std::filesystem::remove(summary_path());
      for (auto& [k, f] : files_) f.open_new();
      if (files_.count("ene")) write_ene_header(files_.at("ene").stream());
      output();
    }
    RunResult res;
    if (opt_.resume) res.resumed_from_step = engine_->steps();
    for (;;) {
      const std::int64_t s = engine_->steps();
      if (!phase_run_ && relaxation_over(s)) start_run_phase(s);
      if (phase_run_ && s >= relax_end_ + run_steps_) break;
      engine_->step();
      const std::int64_t n = engine_->steps();
      if (opt_.progress && n % std::max<std::int64_t>(1, opt_.progress_every) == 0)
        opt_.progress(n, (phase_run_ ? relax_end_ : std::max(s, relax_limit_)) + run_steps_);
      if (every_ && n % every_ == 0) output();
      if (ckpt_ && n % ckpt_ == 0) checkpoint();
      if (opt_.stop_after_steps >= 0 && n >= opt_.stop_after_steps) {
        for (auto& [k, f] : files_) f.flush_and_size();
        res.steps = n;
        return res;  // as if the process died here: nothing is committed
      }
    }
    if (!every_ || engine_->steps() % every_ != 0) output();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.summary = summary(wall);
    for (auto& [k, f] : files_) f.commit();
    if (sc_.output.writes("vtk")) write_pvd();
    write_file_atomically(summary_path(), res.summary.dump(1) + "\n");
    std::filesystem::remove(checkpoint_path());
    res.completed = true;
    res.steps = engine_->steps();
    return res;
  }

 private:
  std::string checkpoint_path() const { return (std::filesystem::path(opt_.out_dir) / "checkpoint.bin").string(); }
  std::string summary_path() const { return (std::filesystem::path(opt_.out_dir) / "summary.json").string(); }

  // The relaxation ends at step s (the state after s steps) when its time is up or the spheres are calm.
  bool relaxation_over(std::int64_t s) const {
    const bool limit = s >= relax_limit_;
    const bool calm = s > 0 && s % relax_check_ == 0 && to_double(engine_->kinetic_energy()) < sc_.relax.kinetic_energy_below;
    return limit || calm;
  }
  // output.vtk_strain_reference = "relaxed": the current state (the end of the relaxation) becomes the reference.
  void set_relaxed_reference(analysis::PointSet<T> points) {
    strain_ref_.emplace(points);
    strain_ref_points_ = std::move(points);
  }

  void start_run_phase(std::int64_t s) {
    if (strain_relaxed_ && !strain_ref_) set_relaxed_reference(validation::engine_points(*engine_));
    phase_run_ = true;
    relax_end_ = s;
    relaxed_at_ = to_double(engine_->time());
    apply_loads();
  }
  void apply_loads() {
    auto loads = loads_;
    for (auto& ld : loads) ld.start += relaxed_at_;
    if (sc_.relax.enabled) engine_->set_loads(std::move(loads));
  }

  static json vec(const math::Vec3<T>& v) { return json::array({to_double(v[0]), to_double(v[1]), to_double(v[2])}); }
  static json mat(const math::Mat3<T>& m) {
    json a = json::array();
    for (std::size_t i = 0; i < 3; ++i) a.push_back(json::array({to_double(m(i, 0)), to_double(m(i, 1)), to_double(m(i, 2))}));
    return a;
  }
  json box_json() const {
    const auto lo = engine_->box_low(), hi = engine_->box_high();
    return {{"low", {to_double(lo[0]), to_double(lo[1]), to_double(lo[2])}}, {"high", {to_double(hi[0]), to_double(hi[1]), to_double(hi[2])}}};
  }
  std::array<double, 6> box6() const {
    const auto lo = engine_->box_low(), hi = engine_->box_high();
    return {to_double(lo[0]), to_double(lo[1]), to_double(lo[2]), to_double(hi[0]), to_double(hi[1]), to_double(hi[2])};
  }

  // One output time: the series the scene asked for and the files it asked for; nothing else.
  void output() {
    const auto& o = sc_.output;
    const double t = to_double(engine_->time());
    const int dg = o.digits;
    const bool any_series = !o.observables.empty() && !(o.observables.size() == 1 && o.wants("positions"));
    if (any_series) series_["time"].push_back(t);
    std::optional<T> pot;
    auto potential = [&] {
      if (!pot) pot = engine_->potential_energy();
      return *pot;
    };
    if (o.wants("energy")) {
      series_["kinetic_energy"].push_back(to_double(engine_->kinetic_energy()));
      series_["potential_energy"].push_back(to_double(potential()));
    }
    if (o.wants("stress")) series_["stress"].push_back(mat(engine_->stress()));
    if (o.wants("contacts")) series_["contact_count"].push_back(engine_->contact_count());
    if (o.wants("wall_forces")) {
      json w = json::array();
      for (const auto& f : engine_->wall_forces()) w.push_back(vec(f));
      series_["wall_forces"].push_back(w);
    }
    if (o.wants("box")) series_["box"].push_back(box_json());
    if (files_.count("ene")) {
      EneRecord r;
      r.time = t;
      r.kinetic = to_double(engine_->kinetic_energy());
      r.elastic = to_double(potential());
      const auto com = engine_->centre_of_mass();
      T grav(0);
      for (std::size_t k = 0; k < 3; ++k) grav -= engine_->mass() * T(engine_->size()) * T(sc_.system.gravity[k]) * com[k];
      r.gravitational = to_double(grav);
      r.centre_of_mass = {to_double(com[0]), to_double(com[1]), to_double(com[2])};
      write_ene(files_.at("ene").stream(), r, dg);
    }
    if (files_.count("data")) {
      DataSnapshot s;
      s.time = t;
      s.box = box6();
      s.particles.resize(engine_->size());
      for (std::size_t i = 0; i < engine_->size(); ++i) {
        const auto x = engine_->wrapped_position(i), v = engine_->velocity(i);
        s.particles[i] = {to_double(x[0]), to_double(x[1]), to_double(x[2]), to_double(v[0]), to_double(v[1]), to_double(v[2]),
                          to_double(engine_->radius()), 0, 0, 0, 0, 0, 0, 0};
      }
      write_data(files_.at("data").stream(), s, dg);
    }
    if (files_.count("fstat")) {
      FstatSnapshot s;
      s.time = t;
      s.box = box6();
      s.rmin = s.rmax = to_double(engine_->radius());
      for (const auto& c : engine_->contacts()) {
        // one line per side; the normal points from j to i (MercuryDPM)
        FstatContact fc;
        fc.time = t;
        fc.i = static_cast<long>(c.i);
        fc.j = c.j;
        fc.point = {to_double(c.point[0]), to_double(c.point[1]), to_double(c.point[2])};
        fc.delta = to_double(c.overlap);
        fc.fn = to_double(c.force);
        fc.normal = {-to_double(c.normal[0]), -to_double(c.normal[1]), -to_double(c.normal[2])};
        s.contacts.push_back(fc);
        if (c.j >= 0) {
          fc.i = c.j;
          fc.j = static_cast<long>(c.i);
          fc.normal = {to_double(c.normal[0]), to_double(c.normal[1]), to_double(c.normal[2])};
          s.contacts.push_back(fc);
        }
      }
      write_fstat(files_.at("fstat").stream(), s, dg);
    }
    if (sc_.output.writes("vtk")) write_vtk(t);
  }

  // VTK for ParaView (lib/io/vtk.hpp): DIR/<name>_particles_<k>.vtu and DIR/<name>_contacts_<k>.vtp per output
  // time k; the .pvd series that lists them is written with the summary.
  void write_vtk(double t) {
    const std::size_t k = vtk_.size();
    const std::string index = fmt::format("_{:06d}", k);
    VtkParticles p;
    VtkField radius{"radius", 1, {}, false}, velocity{"velocity", 3, {}, false}, disp{"displacement", 3, {}, false}, id{"id", 1, {}, true};
    for (std::size_t i = 0; i < engine_->size(); ++i) {
      const auto x = engine_->wrapped_position(i), v = engine_->velocity(i), d = engine_->displacement(i);
      p.points.push_back({to_double(x[0]), to_double(x[1]), to_double(x[2])});
      radius.values.push_back(to_double(engine_->radius()));
      id.values.push_back(static_cast<double>(i));
      for (std::size_t c = 0; c < 3; ++c) velocity.values.push_back(to_double(v[c])), disp.values.push_back(to_double(d[c]));
    }
    p.point_data = {radius, velocity, disp, id};
    // The output at the step where the relaxation ends is the relaxed reference itself (zero strain): the
    // reference is made here, before the main loop's check at that step finds the same end.
    if (strain_relaxed_ && !strain_ref_ && !phase_run_ && relaxation_over(engine_->steps()))
      set_relaxed_reference(validation::engine_points(*engine_));
    if (strain_ref_) {
      add_vtk_strains(p.point_data, *strain_ref_, validation::engine_points(*engine_), sc_.output.vtk_strain);
    } else {
      // during the relaxation the relaxed reference does not exist yet: the same arrays as later, every sphere
      // not computable (zeros, valid = 0), so the series keeps one set of arrays for ParaView
      for (const auto& name : sc_.output.vtk_strain) {
        analysis::ParticleStrains<T> none;
        none.name = name;
        none.symmetric.resize(engine_->size());
        none.valid.assign(engine_->size(), 0);
        add_vtk_strain(p.point_data, none);
      }
    }
    VtkLines l;
    VtkField overlap{"overlap", 1, {}, false}, force{"normal_force", 1, {}, false}, normal{"normal", 3, {}, false}, ci{"i", 1, {}, true}, cj{"j", 1, {}, true};
    for (const auto& c : engine_->contacts()) {
      // from the centre of i along the normal by the branch length: the partner's image across a periodic face
      const auto x = engine_->wrapped_position(c.i);
      const auto e = l.points.size();
      l.points.push_back({to_double(x[0]), to_double(x[1]), to_double(x[2])});
      l.points.push_back({to_double(x[0] + c.branch_length * c.normal[0]), to_double(x[1] + c.branch_length * c.normal[1]),
                          to_double(x[2] + c.branch_length * c.normal[2])});
      l.lines.push_back({static_cast<std::int64_t>(e), static_cast<std::int64_t>(e + 1)});
      overlap.values.push_back(to_double(c.overlap));
      force.values.push_back(to_double(c.force));
      for (std::size_t q = 0; q < 3; ++q) normal.values.push_back(to_double(c.normal[q]));
      ci.values.push_back(static_cast<double>(c.i));
      cj.values.push_back(static_cast<double>(c.j));
    }
    l.cell_data = {overlap, force, normal, ci, cj};
    const auto dir = std::filesystem::path(opt_.out_dir);
    std::ostringstream pv, cv;
    write_vtu(pv, p);
    write_vtp(cv, l);
    const std::string pf = sc_.output.name + "_particles" + index + ".vtu", cf = sc_.output.name + "_contacts" + index + ".vtp";
    write_file_atomically((dir / pf).string(), pv.str());
    write_file_atomically((dir / cf).string(), cv.str());
    vtk_.push_back({{"time", t}, {"particles", pf}, {"contacts", cf}});
  }
  void write_pvd() const {
    std::vector<PvdEntry> e;
    for (const auto& v : vtk_) {
      e.push_back({v["time"].get<double>(), 0, v["particles"].get<std::string>()});
      e.push_back({v["time"].get<double>(), 1, v["contacts"].get<std::string>()});
    }
    std::ostringstream os;
    io::write_pvd(os, e);
    write_file_atomically((std::filesystem::path(opt_.out_dir) / (sc_.output.name + ".pvd")).string(), os.str());
  }

  json summary(double wall_seconds) const {
    json j;
    const auto& pk = sc_.system.packing;
    j["N"] = engine_->size();
    if (pk.boundary == packing::BoundaryKind::walls) {
      json w;
      const auto pos = engine_->wall_positions();
      const auto f = engine_->wall_forces();
      const char* names[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
      for (std::size_t k = 0; k < 6; ++k) w[names[k]] = {{"position", to_double(pos[k])}, {"force", vec(f[k])}};
      j["walls"] = w;
    } else {
      j["box"] = box_json();
    }
    const T V = engine_->volume();
    j["volume"] = to_double(V);
    // sphere volume over box volume, as the thesis' ene files (overlaps not subtracted)
    const T a = engine_->radius();
    j["volume_fraction"] = to_double(T(engine_->size()) * T(4) / T(3) * dem::pi<T>() * a * a * a / V);
    j["kinetic_energy"] = to_double(engine_->kinetic_energy());
    j["potential_energy"] = to_double(engine_->potential_energy());
    j["stress"] = mat(engine_->stress());
    j["stress_convention"] = "eq. 11, sigma_ij = (1/V) sum_c l_i F_j with l = x_2 - x_1 and F the force on sphere 1: tension positive";
    j["time"] = to_double(engine_->time());
    j["steps"] = engine_->steps();
    j["dt"] = dt_;
    j["wall_seconds"] = wall_seconds;
    j["precision"] = dem::precision_name(sc_.precision);
    if (sc_.relax.enabled) j["relaxed_at"] = relaxed_at_;
    if (sc_.output.writes("vtk")) j["vtk"] = {{"pvd", sc_.output.name + ".pvd"}, {"outputs", vtk_.size()}};
    if (strain_ref_) {
      j["vtk"]["strain"] = {{"definitions", sc_.output.vtk_strain}, {"reference", sc_.output.vtk_strain_reference},
                            {"reference_time", strain_relaxed_ ? relaxed_at_ : 0.0}};
      if (strain_relaxed_) j["vtk"]["strain"]["before_reference"] = "zeros with valid = 0 (the relaxation is not over)";
    }
    if (!series_.empty()) j["series"] = series_;
    if (sc_.output.wants("contacts")) j["contact_count"] = engine_->contact_count();
    if (sc_.output.wants("positions")) {
      json p = json::array();
      for (std::size_t i = 0; i < engine_->size(); ++i) p.push_back(vec(engine_->wrapped_position(i)));
      j["positions"] = p;
    }
    return j;
  }

  void checkpoint() {
    std::ostringstream os(std::ios::binary);
    os.write(kMagic, 8);
    auto pod = [&](const auto& x) { os.write(reinterpret_cast<const char*>(&x), sizeof x); };
    pod(static_cast<std::uint8_t>(phase_run_));
    pod(relax_end_);
    pod(relaxed_at_);
    for (const char* f : {"ene", "fstat", "data"}) {
      const std::uint64_t off = files_.count(f) ? files_.at(f).flush_and_size() : 0;
      pod(off);
    }
    const std::string s = series_.dump();
    pod(static_cast<std::uint64_t>(s.size()));
    os.write(s.data(), static_cast<std::streamsize>(s.size()));
    const std::string v = vtk_.dump();  // the VTK files written so far (for the .pvd)
    pod(static_cast<std::uint64_t>(v.size()));
    os.write(v.data(), static_cast<std::streamsize>(v.size()));
    // 003: the relaxed strain reference once made (the initial one is rebuilt from the scene): its box and points
    const bool ref = strain_relaxed_ && strain_ref_;
    pod(static_cast<std::uint8_t>(ref));
    if (ref) {
      const auto& ps = strain_ref_points_;
      pod(static_cast<std::uint64_t>(ps.size()));
      for (std::size_t k = 0; k < 3; ++k) write_scalar(os, ps.box_low[k]), write_scalar(os, ps.box_length[k]);
      for (const auto& x : ps.position)
        for (std::size_t k = 0; k < 3; ++k) write_scalar(os, x[k]);
    }
    engine_->save(os);
    write_file_atomically(checkpoint_path(), os.str());
  }

  void resume() {
    std::ifstream in(checkpoint_path(), std::ios::binary);
    if (!in) throw std::invalid_argument(checkpoint_path() + ": no checkpoint to resume from");
    char magic[8];
    in.read(magic, 8);
    const std::string m(magic, 8);
    if (!in || (m != std::string(kMagic, 8) && m != std::string(kMagic002, 8)))
      throw std::runtime_error(checkpoint_path() + ": not a grainproof run checkpoint");
    auto pod = [&](auto& x) { in.read(reinterpret_cast<char*>(&x), sizeof x); };
    std::uint8_t ph = 0;
    pod(ph);
    phase_run_ = ph != 0;
    pod(relax_end_);
    pod(relaxed_at_);
    for (const char* f : {"ene", "fstat", "data"}) {
      std::uint64_t off = 0;
      pod(off);
      if (files_.count(f)) files_.at(f).resume_at(off);
    }
    std::uint64_t len = 0;
    pod(len);
    std::string s(len, '\0');
    in.read(s.data(), static_cast<std::streamsize>(len));
    series_ = len ? json::parse(s) : json();
    pod(len);
    std::string v(len, '\0');
    in.read(v.data(), static_cast<std::streamsize>(len));
    vtk_ = json::parse(v);
    std::uint8_t ref = 0;  // 002 has no reference block
    if (m == std::string(kMagic, 8)) pod(ref);
    if (ref) {
      if (!strain_relaxed_)
        throw std::runtime_error(checkpoint_path() + ": holds a relaxed strain reference, the scene has output.vtk_strain_reference = \"" +
                                 sc_.output.vtk_strain_reference + "\" (not the scene of this checkpoint)");
      std::uint64_t n = 0;
      pod(n);
      if (n != engine_->size())
        throw std::runtime_error(checkpoint_path() + ": strain reference of " + std::to_string(n) + " spheres, the scene has " +
                                 std::to_string(engine_->size()));
      auto ps = validation::engine_points(*engine_);  // boundary kind and radii from the scene
      for (std::size_t k = 0; k < 3; ++k) read_scalar(in, ps.box_low[k]), read_scalar(in, ps.box_length[k]);
      for (auto& x : ps.position)
        for (std::size_t k = 0; k < 3; ++k) read_scalar(in, x[k]);
      if (!in) throw std::runtime_error(checkpoint_path() + ": truncated strain reference");
      set_relaxed_reference(std::move(ps));
    } else if (strain_relaxed_ && phase_run_) {
      throw std::runtime_error(checkpoint_path() + ": written after the relaxation without its strain reference (" + m +
                               "), output.vtk_strain_reference = \"relaxed\" needs it: run again without --resume");
    }
    engine_->load(in);
    if (phase_run_) apply_loads();
  }

  const Scene& sc_;
  const RunOptions& opt_;
  std::unique_ptr<dem::Engine<T>> engine_;
  std::vector<dem::Load> loads_;
  double dt_ = 0;
  std::int64_t every_ = 0, ckpt_ = 0, relax_check_ = 100, relax_limit_ = 0, run_steps_ = 0, relax_end_ = 0;
  double relaxed_at_ = 0.0;
  bool phase_run_ = true;
  json series_;
  json vtk_ = json::array();  // per VTK output time: {time, particles, contacts}
  std::optional<analysis::ParticleStrainSystem<T>> strain_ref_;  // output.vtk_strain: the reference state
  bool strain_relaxed_ = false;                                    // output.vtk_strain_reference = "relaxed"
  analysis::PointSet<T> strain_ref_points_;                        // "relaxed": the reference's points (for the checkpoint)
  std::map<std::string, GrowingFile> files_;
};

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out: an output directory is required");
  auto wrap = [&](auto&& runner_factory) -> RunResult {
    try {
      auto r = runner_factory();
      return r.run();
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind(scene.path, 0) == 0) throw;
      throw std::invalid_argument(scene.path + ": " + msg);
    }
  };
  switch (scene.precision) {
    case dem::Precision::double_: return wrap([&] { return Runner<double>(scene, options); });
    case dem::Precision::quad: return wrap([&] { return Runner<dem::quad>(scene, options); });
    case dem::Precision::mpfr50: return wrap([&] { return Runner<dem::mpfr50>(scene, options); });
  }
  throw std::logic_error("run_scene: unknown precision");
}

}  // namespace grainproof::io
