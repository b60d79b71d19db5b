// MercuryDPM's output formats (.data, .fstat, .ene), writers and readers. The writers write what
// MercuryDPM's trunk writes for a 3D run; the readers also take the variants MercuryDPM writes elsewhere
// (see below). MercuryDPM writes 10 significant digits, which loses a 1e-6 overlap's accuracy (an overlap
// is the difference of two 1e-3 numbers); grainproof writes 17 by default (a double round-trips), and
// the readers accept any number of digits.
//   .data  per snapshot a header line, then one line per particle (DPMBase::outputXBallsData):
//          3D  "N time xmin ymin zmin xmax ymax zmax" + "x y z vx vy vz r e1 e2 e3 wx wy wz info" (format 14)
//          3D  same header + "x z y vx vz vy r info" (XBalls format 7: y and z swapped, 8 columns)
//          2D  "N time xmin ymin xmax ymax" + "x y vx vy r angleZ omegaZ info" (format 8)
//          The reader maps all three onto the 14 columns of format 14 (missing values 0; 2D angle and
//          angular velocity into e3 and wz as written, the 2D box z range 0..0). All snapshots of a file
//          have the first one's layout (a 2D header after a 3D one, or a format-7 line in a format-14 file,
//          is an error: it is how a particle count that does not match the lines shows).
//          The writer writes format 14, or format 8 when DataSnapshot::format == 8 (a 2D run: z, vz, e1, e2,
//          wx, wy and the box z range are not written).
//   .fstat per snapshot: "# time marker" (marker 1: columns 4-6 are the contact point; 0: older files,
//          a center), "# xmin ymin zmin xmax ymax zmax", "# rmin rmax 0 0 0 0" (nan nan when there are no
//          particles), then per contact and side "time i j cx cy cz delta deltat fn ft nx ny nz tx ty tz"
//          (normal from j to i, each sphere pair twice, a wall partner as j = -wallIndex - 1); indices are
//          0-based (sphere number = index + 1). A restarted run appends further snapshots the same way.
//   .ene   a header line of column names, right-aligned with setw (so it may start with blanks):
//          "time gravitEnergy traKineticEnergy rotKineticEnergy elasticEnergy centerOfMassX centerOfMassY
//          centerOfMassZ"; coupled codes write more columns (mass, momentum_X, ...): the header names decide.
//          A restarted (appended) run or concatenated per-step files repeat or omit the header; without
//          any header the 8 columns above are assumed. nan is accepted (MercuryDPM writes it for m = 0).
// Readers throw std::runtime_error "<name>:<line>: expected <what>, found \"<text>\"" on malformed or
// truncated input.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace grainproof::io {

struct DataSnapshot {
  double time = 0;
  std::array<double, 6> box{};                    // xmin ymin zmin xmax ymax zmax
  std::vector<std::array<double, 14>> particles;  // x y z vx vy vz r e1 e2 e3 wx wy wz info
  int format = 14;                                // as read: 14, 7 or 8; the writer writes 8 if 8, else 14
  std::vector<std::size_t> line;                  // as read: the file line (1-based) of each particle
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
  bool contact_point = true;  // header marker 1 (contact point) or 0 (older files)
  std::vector<FstatContact> contacts;
};

struct EneRecord {
  double time = 0, gravitational = 0, kinetic = 0, rotational = 0, elastic = 0;
  std::array<double, 3> center_of_mass{};
};

void write_data(std::ostream& os, const DataSnapshot& s, int digits = 17);
void write_fstat(std::ostream& os, const FstatSnapshot& s, int digits = 17);
void write_ene_header(std::ostream& os);
void write_ene(std::ostream& os, const EneRecord& r, int digits = 17);

// `name` is the file name the messages cite.
std::vector<DataSnapshot> read_data(std::istream& is, const std::string& name = "<.data>");
std::vector<FstatSnapshot> read_fstat(std::istream& is, const std::string& name = "<.fstat>");
std::vector<EneRecord> read_ene(std::istream& is, const std::string& name = "<.ene>");

std::vector<DataSnapshot> read_data_file(const std::string& path);
std::vector<FstatSnapshot> read_fstat_file(const std::string& path);
std::vector<EneRecord> read_ene_file(const std::string& path);

}  // namespace grainproof::io
