#include "lib/sim/run_scene.hpp"

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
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
#include "lib/physics/sphere.hpp"
#include "lib/sim/engine_points.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/sim/random_packing.hpp"
#include "lib/sim/run_outputs.hpp"

namespace grainproof::sim {

namespace {

using math::to_double;
using nlohmann::json;

constexpr char kMagic[8] = {'G', 'P', 'R', 'U', 'N', '0', '0', '3'};     // 003: + the relaxed strain reference
constexpr char kMagic002[8] = {'G', 'P', 'R', 'U', 'N', '0', '0', '2'};  // 002: + the VTK file list (still read)

using dem::serialize::read_scalar;  // lib/dem/serialize.hpp: the encoding of the engine's own checkpoint
using dem::serialize::write_scalar;

// The least multiple of `every` after `step` (every > 0).
std::int64_t next_multiple(std::int64_t step, std::int64_t every) { return (step / every + 1) * every; }

// What `grainproof run` records: the outputs at t = 0, every output.every and at the end, the checkpoints, the
// progress, the summary; and the restart from a checkpoint.
template <class T>
class SceneWriter final : public Observer<T> {
 public:
  SceneWriter(const io::Scene& sc, const RunOptions& opt, Protocol<T>& protocol) : sc_(sc), opt_(opt), protocol_(protocol) {
    const Schedule& s = protocol.schedule();
    every_ = s.output_every;
    ckpt_ = interval_steps(opt.checkpoint_every, s.dt);
    const std::string stem = (std::filesystem::path(opt.out_dir) / sc.output.name).string();
    for (const char* f : {"ene", "fstat", "data"})
      if (sc.output.writes(f)) files_.emplace(f, io::GrowingFile(stem + "." + f));
    // Per-particle strain in the .vtu only when asked, against a reference tessellated once. "initial": the
    // state at t = 0 (the first output, the state the "displacement" field counts from); a resumed run rebuilds
    // it from the same spec. "relaxed": the state at the end of [relax] (where the loads start), made when the
    // relaxation ends (set_relaxed_reference); a checkpoint after that stores its points.
    const bool strain = sc.output.writes("vtk") && !sc.output.vtk_strain.empty();
    strain_relaxed_ = strain && sc.output.vtk_strain_reference == "relaxed";
    if (strain_relaxed_ && !sc.relax.enabled)  // the parser says so too; a scene built in code may not
      throw std::invalid_argument(
          "output.vtk_strain_reference = \"relaxed\": needs a [relax] table (the reference is the state at the end of the relaxation)");
    if (strain && !strain_relaxed_) strain_ref_.emplace(engine_points(engine()));
  }

  // A new run: no checkpoint or summary of an earlier one, the files started.
  void begin() {
    std::filesystem::remove(checkpoint_path());
    std::filesystem::remove(summary_path());
    for (auto& [k, f] : files_) f.open_new();
    if (files_.count("ene")) io::write_ene_header(files_.at("ene").stream());
    // lattice = "random": the generated packing as a MercuryDPM .data file that [packing] file = reads back
    const auto& spec = engine().spec();
    if (sc_.system.random && spec.particles) {
      std::ostringstream os;
      io::write_data(os, packing_snapshot(*spec.particles, spec.dimension), 17);
      io::write_file_atomically((std::filesystem::path(opt_.out_dir) / (sc_.output.name + ".packing.data")).string(), os.str());
    }
  }
  void resume();
  // The run completed: the files committed, the .pvd and the summary written, the checkpoint removed.
  json finish(double wall_seconds) {
    json summary = summary_json(wall_seconds);
    for (auto& [k, f] : files_) f.commit();
    if (sc_.output.writes("vtk")) write_pvd();
    io::write_file_atomically(summary_path(), summary.dump(1) + "\n");
    std::filesystem::remove(checkpoint_path());
    return summary;
  }
  // Stopped (--stop-after-steps): the files flushed as a killed process leaves them, nothing committed.
  void abandon() {
    for (auto& [k, f] : files_) f.flush_and_size();
  }

  void on_start(const dem::Engine<T>&) override { output(); }
  void on_relaxed(const dem::Engine<T>& e, bool) override {
    if (strain_relaxed_ && !strain_ref_) set_relaxed_reference(engine_points(e));
  }
  std::int64_t next_step(std::int64_t s) const override {
    std::int64_t n = no_step;
    if (opt_.progress) n = std::min(n, next_multiple(s, std::max<std::int64_t>(1, opt_.progress_every)));
    if (every_) n = std::min(n, next_multiple(s, every_));
    if (ckpt_) n = std::min(n, next_multiple(s, ckpt_));
    if (opt_.stop_after_steps >= 0) n = std::min(n, std::max(s + 1, opt_.stop_after_steps));
    return n;
  }
  bool on_step(const dem::Engine<T>& e, const Phase& ph) override {
    const std::int64_t n = e.steps();
    const Schedule& s = protocol_.schedule();
    if (opt_.progress && n % std::max<std::int64_t>(1, opt_.progress_every) == 0)
      opt_.progress(n, (ph.relaxing ? s.relax_limit : ph.relax_end) + s.run_steps);
    if (every_ && n % every_ == 0) output();
    if (ckpt_ && n % ckpt_ == 0) checkpoint(ph);
    return !(opt_.stop_after_steps >= 0 && n >= opt_.stop_after_steps);  // as if the process died here
  }
  void on_end(const dem::Engine<T>& e, const Phase&) override {
    if (!every_ || e.steps() % every_ != 0) output();
  }

 private:
  const dem::Engine<T>& engine() const { return protocol_.engine(); }
  std::string checkpoint_path() const { return (std::filesystem::path(opt_.out_dir) / "checkpoint.bin").string(); }
  std::string summary_path() const { return (std::filesystem::path(opt_.out_dir) / "summary.json").string(); }

  // output.vtk_strain_reference = "relaxed": the current state (the end of the relaxation) becomes the reference.
  void set_relaxed_reference(core::PointSet<T> points) {
    strain_ref_.emplace(points);
    strain_ref_points_ = std::move(points);
  }
  void output();
  void write_vtk(double t);
  void write_pvd() const;
  json summary_json(double wall_seconds) const;
  void checkpoint(const Phase& ph);

  const io::Scene& sc_;
  const RunOptions& opt_;
  Protocol<T>& protocol_;
  std::int64_t every_ = 0, ckpt_ = 0;
  json series_;
  json vtk_ = json::array();                                     // per VTK output time: {time, particles, contacts}
  std::optional<analysis::ParticleStrainSystem<T>> strain_ref_;  // output.vtk_strain: the reference state
  bool strain_relaxed_ = false;                                  // output.vtk_strain_reference = "relaxed"
  core::PointSet<T> strain_ref_points_;                          // "relaxed": the reference's points (for the checkpoint)
  std::map<std::string, io::GrowingFile> files_;
};

// One output time: the series the scene asked for and the files it asked for; nothing else.
template <class T>
void SceneWriter<T>::output() {
  const auto& o = sc_.output;
  const auto& e = engine();
  const double t = to_double(e.time());
  std::optional<T> pot;
  auto potential = [&] {
    if (!pot) pot = e.potential_energy();
    return *pot;
  };
  const bool any_series = !o.observables.empty() && !(o.observables.size() == 1 && o.wants("positions"));
  if (any_series) series_["time"].push_back(t);
  if (o.wants("energy")) {
    series_["kinetic_energy"].push_back(to_double(e.kinetic_energy()));
    series_["potential_energy"].push_back(to_double(potential()));
  }
  if (o.wants("stress")) series_["stress"].push_back(outputs::mat(e.stress(), e.dimension()));
  if (o.wants("contacts")) series_["contact_count"].push_back(e.contact_count());
  if (o.wants("wall_forces")) {
    json w = json::array();
    const auto fw = e.wall_forces();
    for (std::size_t k = 0; k < (e.dimension() == 2 ? 4u : 6u); ++k) w.push_back(outputs::vec(fw[k], e.dimension()));
    series_["wall_forces"].push_back(w);
  }
  if (o.wants("box")) series_["box"].push_back(outputs::box_json(e));
  if (files_.count("ene")) io::write_ene(files_.at("ene").stream(), outputs::ene_record(e, potential(), sc_.system.gravity), o.digits);
  if (files_.count("data")) io::write_data(files_.at("data").stream(), outputs::data_snapshot(e), o.digits);
  if (files_.count("fstat")) io::write_fstat(files_.at("fstat").stream(), outputs::fstat_snapshot(e), o.digits);
  if (o.writes("vtk")) write_vtk(t);
}

// VTK for ParaView (lib/io/vtk.hpp): DIR/<name>_particles_<k>.vtu and DIR/<name>_contacts_<k>.vtp per output
// time k; the .pvd series that lists them is written with the summary.
template <class T>
void SceneWriter<T>::write_vtk(double t) {
  const auto& e = engine();
  const std::string index = fmt::format("_{:06d}", vtk_.size());
  io::VtkParticles p = outputs::vtk_particles(e);
  // The output at the step where the relaxation ends is the relaxed reference itself (zero strain): the
  // reference is made here, before the protocol's check at that step finds the same end.
  if (strain_relaxed_ && !strain_ref_ && protocol_.relaxation_ends_now()) set_relaxed_reference(engine_points(e));
  if (strain_ref_) {
    io::add_vtk_strains(p.point_data, *strain_ref_, engine_points(e), sc_.output.vtk_strain);
  } else {
    // during the relaxation the relaxed reference does not exist yet: the same arrays as later, every sphere
    // not computable (zeros, valid = 0), so the series keeps one set of arrays for ParaView
    for (const auto& name : sc_.output.vtk_strain) {
      analysis::ParticleStrains<T> none;
      none.name = name;
      none.symmetric.resize(e.size());
      none.valid.assign(e.size(), 0);
      io::add_vtk_strain(p.point_data, none);
    }
  }
  const io::VtkLines l = outputs::vtk_contacts(e);
  const auto dir = std::filesystem::path(opt_.out_dir);
  std::ostringstream pv, cv;
  io::write_vtu(pv, p);
  io::write_vtp(cv, l);
  const std::string pf = sc_.output.name + "_particles" + index + ".vtu", cf = sc_.output.name + "_contacts" + index + ".vtp";
  io::write_file_atomically((dir / pf).string(), pv.str());
  io::write_file_atomically((dir / cf).string(), cv.str());
  vtk_.push_back({{"time", t}, {"particles", pf}, {"contacts", cf}});
}

template <class T>
void SceneWriter<T>::write_pvd() const {
  std::vector<io::PvdEntry> e;
  for (const auto& v : vtk_) {
    e.push_back({v["time"].get<double>(), 0, v["particles"].get<std::string>()});
    e.push_back({v["time"].get<double>(), 1, v["contacts"].get<std::string>()});
  }
  std::ostringstream os;
  io::write_pvd(os, e);
  io::write_file_atomically((std::filesystem::path(opt_.out_dir) / (sc_.output.name + ".pvd")).string(), os.str());
}

template <class T>
json SceneWriter<T>::summary_json(double wall_seconds) const {
  const auto& e = engine();
  json j;
  j["N"] = e.size();
  const int dim = e.dimension();
  if (dim == 2) j["dimension"] = 2;
  if (sc_.system.packing.boundary == packing::BoundaryKind::walls) {
    json w;
    const auto pos = e.wall_positions();
    const auto f = e.wall_forces();
    const char* names[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
    for (std::size_t k = 0; k < (dim == 2 ? 4u : 6u); ++k)
      w[names[k]] = {{"position", to_double(pos[k])}, {"force", outputs::vec(f[k], dim)}};
    j["walls"] = w;
  } else {
    j["box"] = outputs::box_json(e);
  }
  const T V = e.volume();
  // 2D: the area and the area fraction
  j[dim == 2 ? "area" : "volume"] = to_double(V);
  j[dim == 2 ? "area_fraction" : "volume_fraction"] = to_double(outputs::solid_fraction(e));  // eqs. 131/142
  j["kinetic_energy"] = to_double(e.kinetic_energy());
  j["potential_energy"] = to_double(e.potential_energy());
  j["stress"] = outputs::mat(e.stress(), dim);
  j["stress_convention"] = "eq. 11, sigma_ij = (1/V) sum_c l_i F_j with l = x_2 - x_1 and F the force on sphere 1: tension positive";
  j["time"] = to_double(e.time());
  j["steps"] = e.steps();
  j["dt"] = protocol_.schedule().dt;
  j["wall_seconds"] = wall_seconds;
  j["precision"] = math::precision_name(sc_.precision);
  const double relaxed_at = protocol_.phase().relaxed_at;
  if (sc_.relax.enabled) j["relaxed_at"] = relaxed_at;
  if (sc_.output.writes("vtk")) j["vtk"] = {{"pvd", sc_.output.name + ".pvd"}, {"outputs", vtk_.size()}};
  if (strain_ref_) {
    j["vtk"]["strain"] = {{"definitions", sc_.output.vtk_strain},
                          {"reference", sc_.output.vtk_strain_reference},
                          {"reference_time", strain_relaxed_ ? relaxed_at : 0.0}};
    if (strain_relaxed_) j["vtk"]["strain"]["before_reference"] = "zeros with valid = 0 (the relaxation is not over)";
  }
  if (!series_.empty()) j["series"] = series_;
  if (sc_.output.wants("contacts")) j["contact_count"] = e.contact_count();
  if (sc_.output.wants("positions")) {
    json p = json::array();
    for (std::size_t i = 0; i < e.size(); ++i) p.push_back(outputs::vec(e.wrapped_position(i), dim));
    j["positions"] = p;
  }
  return j;
}

template <class T>
void SceneWriter<T>::checkpoint(const Phase& ph) {
  std::ostringstream os(std::ios::binary);
  os.write(kMagic, 8);
  auto pod = [&](const auto& x) { os.write(reinterpret_cast<const char*>(&x), sizeof x); };
  pod(static_cast<std::uint8_t>(!ph.relaxing));
  pod(ph.relax_end);
  pod(ph.relaxed_at);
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
  engine().save(os);
  io::write_file_atomically(checkpoint_path(), os.str());
}

template <class T>
void SceneWriter<T>::resume() {
  std::ifstream in(checkpoint_path(), std::ios::binary);
  if (!in) throw std::invalid_argument(checkpoint_path() + ": no checkpoint to resume from");
  char magic[8];
  in.read(magic, 8);
  const std::string m(magic, 8);
  if (!in || (m != std::string(kMagic, 8) && m != std::string(kMagic002, 8)))
    throw std::runtime_error(checkpoint_path() + ": not a grainproof run checkpoint");
  auto pod = [&](auto& x) { in.read(reinterpret_cast<char*>(&x), sizeof x); };
  Phase ph;
  std::uint8_t run_phase = 0;
  pod(run_phase);
  ph.relaxing = run_phase == 0;
  pod(ph.relax_end);
  pod(ph.relaxed_at);
  // Everything is read and checked before an output file is touched: a damaged checkpoint is an error that
  // leaves the .part files as they are (a later resume from a good checkpoint still works).
  std::array<std::uint64_t, 3> offsets{};  // ene, fstat, data
  for (auto& off : offsets) pod(off);
  const auto file_size = static_cast<std::uint64_t>(std::filesystem::file_size(checkpoint_path()));
  auto block = [&](const char* what, bool may_be_empty) {
    std::uint64_t len = 0;
    pod(len);
    const auto here = static_cast<std::uint64_t>(in ? static_cast<std::streamoff>(in.tellg()) : 0);
    if (!in || len > file_size - here)
      throw std::runtime_error(checkpoint_path() + ": truncated or damaged (" + what + " block); no output file was changed");
    std::string text(len, '\0');
    in.read(text.data(), static_cast<std::streamsize>(len));
    if (!in) throw std::runtime_error(checkpoint_path() + ": truncated (" + what + " block); no output file was changed");
    if (len == 0 && may_be_empty) return json();
    try {
      return json::parse(text);
    } catch (const json::exception& e) {
      throw std::runtime_error(checkpoint_path() + ": the " + what + " block is not valid JSON (" + e.what() +
                               "); no output file was changed");
    }
  };
  series_ = block("time series", true);
  vtk_ = block("VTK index", false);
  std::uint8_t ref = 0;  // 002 has no reference block
  if (m == std::string(kMagic, 8)) pod(ref);
  if (ref) {
    if (!strain_relaxed_)
      throw std::runtime_error(checkpoint_path() + ": holds a relaxed strain reference, the scene has output.vtk_strain_reference = \"" +
                               sc_.output.vtk_strain_reference + "\" (not the scene of this checkpoint)");
    std::uint64_t n = 0;
    pod(n);
    if (n != engine().size())
      throw std::runtime_error(checkpoint_path() + ": strain reference of " + std::to_string(n) + " spheres, the scene has " +
                               std::to_string(engine().size()));
    auto ps = engine_points(engine());  // boundary kind and radii from the scene
    for (std::size_t k = 0; k < 3; ++k) read_scalar(in, ps.box_low[k]), read_scalar(in, ps.box_length[k]);
    for (auto& x : ps.position)
      for (std::size_t k = 0; k < 3; ++k) read_scalar(in, x[k]);
    if (!in) throw std::runtime_error(checkpoint_path() + ": truncated strain reference");
    set_relaxed_reference(std::move(ps));
  } else if (strain_relaxed_ && !ph.relaxing) {
    throw std::runtime_error(checkpoint_path() + ": written after the relaxation without its strain reference (" + m +
                             "), output.vtk_strain_reference = \"relaxed\" needs it: run again without --resume");
  }
  try {
    protocol_.engine().load(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(checkpoint_path() + ": " + e.what() + " (engine state); no output file was changed");
  }
  if (!in) throw std::runtime_error(checkpoint_path() + ": truncated (engine state); no output file was changed");
  const char* names[] = {"ene", "fstat", "data"};
  for (std::size_t k = 0; k < 3; ++k)
    if (files_.count(names[k])) files_.at(names[k]).resume_at(offsets[k]);
  protocol_.resume(ph);
}

template <class T>
RunResult run_in(const io::Scene& sc, const RunOptions& opt) {
  Protocol<T> protocol(sc);
  SceneWriter<T> writer(sc, opt, protocol);
  ProbeObserver<T> probe(opt.probe);
  std::vector<Observer<T>*> observers{&writer};
  if (opt.probe) observers.push_back(&probe);
  std::filesystem::create_directories(opt.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  RunResult res;
  if (opt.resume) {
    writer.resume();
    res.resumed_from_step = protocol.engine().steps();
  } else {
    writer.begin();
  }
  const bool completed = protocol.run(observers, opt.resume);
  res.steps = protocol.engine().steps();
  if (!completed) {
    writer.abandon();
    return res;
  }
  res.summary = writer.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  res.completed = true;
  return res;
}

}  // namespace

RunResult run_scene(const io::Scene& scene, const RunOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out: an output directory is required");
  auto wrap = [&](auto run) -> RunResult {
    try {
      return run(scene, options);
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind(scene.path, 0) == 0) throw;
      throw std::invalid_argument(scene.path + ": " + msg);
    }
  };
  switch (scene.precision) {
    case math::Precision::double_:
      return wrap(run_in<double>);
    case math::Precision::quad:
      return wrap(run_in<math::quad>);
    case math::Precision::mpfr50:
      return wrap(run_in<math::mpfr50>);
  }
  throw std::logic_error("run_scene: unknown precision");
}

}  // namespace grainproof::sim
