// MercuryDPM's output formats (.data, .fstat, .ene) as MercuryDPM's trunk writes them, writers and
// readers. MercuryDPM writes 10 significant digits, which loses a 1e-6 overlap's accuracy (an overlap
// is the difference of two 1e-3 numbers); grainproof writes 17 by default (a double round-trips), and
// the readers accept any number of digits.
//   .data  per snapshot: "N time xmin ymin zmin xmax ymax zmax", then per particle
//          "x y z vx vy vz r e1 e2 e3 wx wy wz info" (Euler angles, angular velocity, info = species)
//   .fstat per snapshot: "# time 1", "# xmin ymin zmin xmax ymax zmax", "# rmin rmax 0 0 0 0", then per
//          contact and side "time i j cx cy cz delta deltat fn ft nx ny nz tx ty tz" (normal from j to
//          i, each sphere pair twice, a wall partner as j = -wallIndex - 1); indices are 0-based
//          (sphere number = index + 1)
//   .ene   a header line "time gravitEnergy traKineticEnergy rotKineticEnergy elasticEnergy
//          centerOfMassX centerOfMassY centerOfMassZ", then one line per output time
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace grainproof::io {

struct DataSnapshot {
  double time = 0;
  std::array<double, 6> box{};                  // xmin ymin zmin xmax ymax zmax
  std::vector<std::array<double, 14>> particles;  // x y z vx vy vz r e1 e2 e3 wx wy wz info
};

struct FstatContact {
  double time = 0;
  long i = 0, j = 0;
  std::array<double, 3> point{};
  double delta = 0, deltat = 0, fn = 0, ft = 0;
  std::array<double, 3> normal{}, tangent{};
};

struct FstatSnapshot {
  double time = 0;
  std::array<double, 6> box{};
  double rmin = 0, rmax = 0;
  std::vector<FstatContact> contacts;
};

struct EneRecord {
  double time = 0, gravitational = 0, kinetic = 0, rotational = 0, elastic = 0;
  std::array<double, 3> centre_of_mass{};
};

void write_data(std::ostream& os, const DataSnapshot& s, int digits = 17);
void write_fstat(std::ostream& os, const FstatSnapshot& s, int digits = 17);
void write_ene_header(std::ostream& os);
void write_ene(std::ostream& os, const EneRecord& r, int digits = 17);

// Readers: throw std::runtime_error naming the line on malformed input.
std::vector<DataSnapshot> read_data(std::istream& is);
std::vector<FstatSnapshot> read_fstat(std::istream& is);
std::vector<EneRecord> read_ene(std::istream& is);

std::vector<DataSnapshot> read_data_file(const std::string& path);
std::vector<FstatSnapshot> read_fstat_file(const std::string& path);
std::vector<EneRecord> read_ene_file(const std::string& path);

}  // namespace grainproof::io
