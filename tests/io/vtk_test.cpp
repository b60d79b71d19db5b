// VTK XML writer (lib/io/vtk.hpp): the files are well-formed XML (parsed back by expat, an independent
// parser), have the structure ParaView's readers need, and every value round-trips exactly (17 significant
// digits); a scene with files = ["vtk"] writes one .vtu/.vtp pair per output time and a .pvd listing them.
#include <gtest/gtest.h>

#include <expat.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include "lib/sim/run_scene.hpp"
#include "lib/io/scene.hpp"
#include "lib/io/vtk.hpp"
#include "tests/fixtures/vtk.hpp"

namespace {

using namespace grainproof;
using grainproof::testing::numbers;
using grainproof::testing::slurp;
namespace fs = std::filesystem;

struct Element {
  std::string name;
  std::map<std::string, std::string> attr;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;
  Element* parent = nullptr;
  const Element* child(const std::string& n) const {
    for (const auto& c : children)
      if (c->name == n) return c.get();
    return nullptr;
  }
  std::vector<const Element*> all(const std::string& n) const {
    std::vector<const Element*> out;
    for (const auto& c : children)
      if (c->name == n) out.push_back(c.get());
    return out;
  }
};

// Parses a whole document with expat; fails the test on any XML error.
std::unique_ptr<Element> parse_xml(const std::string& text) {
  auto root = std::make_unique<Element>();
  Element* cur = root.get();
  XML_Parser p = XML_ParserCreate(nullptr);
  XML_SetUserData(p, &cur);
  XML_SetElementHandler(
      p,
      [](void* ud, const XML_Char* name, const XML_Char** atts) {
        auto& c = *static_cast<Element**>(ud);
        auto e = std::make_unique<Element>();
        e->name = name;
        for (int k = 0; atts[k]; k += 2) e->attr[atts[k]] = atts[k + 1];
        e->parent = c;
        c->children.push_back(std::move(e));
        c = c->children.back().get();
      },
      [](void* ud, const XML_Char*) {
        auto& c = *static_cast<Element**>(ud);
        c = c->parent;
      });
  XML_SetCharacterDataHandler(p, [](void* ud, const XML_Char* s, int len) { (*static_cast<Element**>(ud))->text.append(s, len); });
  const bool ok = XML_Parse(p, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_OK;
  const std::string err =
      ok ? "" : XML_ErrorString(XML_GetErrorCode(p)) + std::string(" at line ") + std::to_string(XML_GetCurrentLineNumber(p));
  XML_ParserFree(p);
  EXPECT_TRUE(ok) << err;
  return root;
}

const Element* array_named(const Element* parent, const std::string& name) {
  for (const auto* a : parent->all("DataArray"))
    if (a->attr.at("Name") == name) return a;
  return nullptr;
}

double full_precision(std::mt19937_64& g) { return std::uniform_real_distribution<double>(-1, 1)(g) * 1e-3; }

TEST(Vtk, ParticlesRoundTripExactlyThroughAnXmlParser) {
  std::mt19937_64 g(5);
  io::VtkParticles p;
  io::VtkField radius{"radius", 1, {}, false}, velocity{"velocity", 3, {}, false}, strain{"strain", 9, {}, false};
  for (int i = 0; i < 17; ++i) {
    p.points.push_back({full_precision(g), full_precision(g), full_precision(g)});
    radius.values.push_back(std::abs(full_precision(g)));
    for (int k = 0; k < 3; ++k) velocity.values.push_back(full_precision(g));
    for (int k = 0; k < 9; ++k) strain.values.push_back(full_precision(g));
  }
  p.point_data = {radius, velocity, strain};
  std::ostringstream os;
  io::write_vtu(os, p);
  const auto doc = parse_xml(os.str());
  const auto* file = doc->child("VTKFile");
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(file->attr.at("type"), "UnstructuredGrid");
  const auto* piece = file->child("UnstructuredGrid")->child("Piece");
  ASSERT_NE(piece, nullptr);
  EXPECT_EQ(piece->attr.at("NumberOfPoints"), "17");
  EXPECT_EQ(piece->attr.at("NumberOfCells"), "17");
  const auto pts = numbers(piece->child("Points")->child("DataArray")->text);
  ASSERT_EQ(pts.size(), 51u);
  for (int i = 0; i < 17; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(pts[3 * i + k], p.points[i][k]);
  // one vertex cell (type 1) per point, offsets 1..N
  const auto* cells = piece->child("Cells");
  const auto conn = numbers(array_named(cells, "connectivity")->text), off = numbers(array_named(cells, "offsets")->text),
             types = numbers(array_named(cells, "types")->text);
  ASSERT_EQ(conn.size(), 17u);
  for (int i = 0; i < 17; ++i) {
    EXPECT_EQ(conn[i], i);
    EXPECT_EQ(off[i], i + 1);
    EXPECT_EQ(types[i], 1);
  }
  for (const auto& f : p.point_data) {
    const auto* a = array_named(piece->child("PointData"), f.name);
    ASSERT_NE(a, nullptr) << f.name;
    EXPECT_EQ(a->attr.at("NumberOfComponents"), std::to_string(f.components));
    EXPECT_EQ(a->attr.at("type"), "Float64");
    EXPECT_EQ(numbers(a->text), f.values) << f.name;
  }
}

TEST(Vtk, ContactLinesRoundTrip) {
  io::VtkLines l;
  l.points = {{0, 0, 0}, {1e-3, 0, 0}, {0, 2e-3, 0}, {1e-3, 1e-3, 1.0 / 3.0}};
  l.lines = {{0, 1}, {2, 3}};
  l.cell_data = {{"overlap", 1, {1.25e-9, 1.0 / 7.0}, false}, {"normal_force", 1, {3.0, 4.5}, false}, {"j", 1, {1, -3}, true}};
  std::ostringstream os;
  io::write_vtp(os, l);
  const auto doc = parse_xml(os.str());
  const auto* piece = doc->child("VTKFile")->child("PolyData")->child("Piece");
  ASSERT_NE(piece, nullptr);
  EXPECT_EQ(piece->attr.at("NumberOfLines"), "2");
  EXPECT_EQ(piece->attr.at("NumberOfPoints"), "4");
  const auto* lines = piece->child("Lines");
  EXPECT_EQ(numbers(array_named(lines, "connectivity")->text), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(numbers(array_named(lines, "offsets")->text), (std::vector<double>{2, 4}));
  EXPECT_EQ(numbers(array_named(piece->child("CellData"), "overlap")->text), l.cell_data[0].values);
  const auto* j = array_named(piece->child("CellData"), "j");
  EXPECT_EQ(j->attr.at("type"), "Int64");
  EXPECT_EQ(numbers(j->text), (std::vector<double>{1, -3}));
  EXPECT_EQ(numbers(piece->child("Points")->child("DataArray")->text)[11], 1.0 / 3.0);
}

TEST(Vtk, BadSizesAndIndicesAreRejectedNamingTheField) {
  io::VtkParticles p;
  p.points = {{0, 0, 0}, {1, 1, 1}};
  p.point_data = {{"velocity", 3, {1, 2, 3}, false}};
  std::ostringstream os;
  try {
    io::write_vtu(os, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"velocity\": 3 values for 2 points x 3"), std::string::npos) << e.what();
  }
  io::VtkLines l;
  l.points = {{0, 0, 0}};
  l.lines = {{0, 1}};
  EXPECT_THROW(io::write_vtp(os, l), std::invalid_argument);
}

TEST(Vtk, PvdSeriesAndEscaping) {
  std::ostringstream os;
  io::write_pvd(os, {{0.0, 0, "a_particles_000000.vtu"}, {0.5, 1, "a&b<\"c\">.vtp"}});
  const auto doc = parse_xml(os.str());
  const auto sets = doc->child("VTKFile")->child("Collection")->all("DataSet");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[1]->attr.at("file"), "a&b<\"c\">.vtp");  // escaped on writing, unescaped by the parser
  EXPECT_EQ(std::strtod(sets[1]->attr.at("timestep").c_str(), nullptr), 0.5);
  EXPECT_EQ(sets[1]->attr.at("part"), "1");
}

TEST(Vtk, SceneWritesASeriesParaViewCanOpen) {
  // A small periodic HCP scene compressed along x, undamped; three output times.
  const auto sc = io::parse_scene(grainproof::testing::periodic_x_compression({.material_extra = "",  // no dashpot
                                                                               .duration = "2e-4",
                                                                               .period = "4e-4",
                                                                               .every = "1e-4",
                                                                               .observables = "[\"positions\", \"contacts\"]",
                                                                               .files = "[\"vtk\", \"data\"]"}),
                                  "vtk.toml");
  const fs::path dir = fs::temp_directory_path() / ("grainproof_vtk_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  sim::RunOptions o;
  o.out_dir = dir.string();
  const auto r = sim::run_scene(sc, o);
  ASSERT_TRUE(r.completed);
  const auto pvd = parse_xml(slurp(dir / "hcp.pvd"));
  const auto sets = pvd->child("VTKFile")->child("Collection")->all("DataSet");
  // t = 0, 1e-4, 2e-4 (and the final state if the step count is no multiple): a particle and a contact file each
  const auto outputs = r.summary["vtk"]["outputs"].get<std::size_t>();
  EXPECT_GE(outputs, 3u);
  ASSERT_EQ(sets.size(), 2 * outputs);
  EXPECT_EQ(sets[0]->attr.at("file"), "hcp_particles_000000.vtu");
  EXPECT_EQ(sets[1]->attr.at("part"), "1");
  EXPECT_EQ(std::strtod(sets[0]->attr.at("timestep").c_str(), nullptr), 0.0);
  EXPECT_EQ(std::strtod(sets.back()->attr.at("timestep").c_str(), nullptr), r.summary["time"].get<double>());
  // The last particle file holds the final positions of summary.json exactly, and the radius.
  const auto vtu = parse_xml(slurp(dir / sets[sets.size() - 2]->attr.at("file")));
  const auto* piece = vtu->child("VTKFile")->child("UnstructuredGrid")->child("Piece");
  const auto pts = numbers(piece->child("Points")->child("DataArray")->text);
  const auto& pos = r.summary["positions"];
  ASSERT_EQ(pts.size(), 3 * pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(pts[3 * i + k], pos[i][k].get<double>());
  for (double a : numbers(array_named(piece->child("PointData"), "radius")->text)) EXPECT_EQ(a, 1e-3);
  // ids are 1-based everywhere a user sees them (the thesis' sphere numbers, as analyze --vtk writes them)
  const auto ids = numbers(array_named(piece->child("PointData"), "id")->text);
  ASSERT_EQ(ids.size(), pos.size());
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], static_cast<double>(i + 1));
  // The last contact file: one line per contact, each as long as its branch (2a - overlap) to 1e-12 relative
  // (the end point is x_i + b n in double: a few ulps of the 1e-3 m coordinates).
  const auto vtp = parse_xml(slurp(dir / sets.back()->attr.at("file")));
  const auto* cp = vtp->child("VTKFile")->child("PolyData")->child("Piece");
  EXPECT_EQ(std::stoul(cp->attr.at("NumberOfLines")), r.summary["contact_count"].get<std::size_t>());
  const auto cpts = numbers(cp->child("Points")->child("DataArray")->text);
  const auto ov = numbers(array_named(cp->child("CellData"), "overlap")->text);
  ASSERT_EQ(cpts.size(), 6 * ov.size());
  ASSERT_FALSE(ov.empty());
  // contact ends as sphere ids 1..N (periodic: no walls, so no negative j)
  const auto ci = numbers(array_named(cp->child("CellData"), "i")->text), cj = numbers(array_named(cp->child("CellData"), "j")->text);
  ASSERT_EQ(ci.size(), ov.size());
  ASSERT_EQ(cj.size(), ov.size());
  for (std::size_t c = 0; c < ov.size(); ++c) {
    EXPECT_GE(ci[c], 1.0);
    EXPECT_LE(ci[c], static_cast<double>(pos.size()));
    EXPECT_GE(cj[c], 1.0);
    EXPECT_LE(cj[c], static_cast<double>(pos.size()));
    EXPECT_NE(ci[c], cj[c]);
  }
  for (std::size_t c = 0; c < ov.size(); ++c) {
    double d2 = 0;
    for (std::size_t k = 0; k < 3; ++k) d2 += (cpts[6 * c + 3 + k] - cpts[6 * c + k]) * (cpts[6 * c + 3 + k] - cpts[6 * c + k]);
    EXPECT_NEAR(std::sqrt(d2), 2e-3 - ov[c], 1e-12 * 2e-3) << c;
    EXPECT_GT(ov[c], 0.0);
  }
  fs::remove_all(dir);
}

}  // namespace
