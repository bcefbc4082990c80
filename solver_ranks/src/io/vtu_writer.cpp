// SPDX-License-Identifier: MIT
#include "io/vtu_writer.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace flightsim::solver {

namespace {

// VTK cell types and the node order of a Gmsh cell in VTK: the same for tetra, pyramid and
// hexa; a VTK wedge's first triangle faces away from the second, a Gmsh prism's towards it.
std::uint8_t vtk_type(CellShape s) {
  switch (s) {
    case CellShape::tetra: return 10;
    case CellShape::hexa: return 12;
    case CellShape::prism: return 13;
    case CellShape::pyramid: return 14;
  }
  return 0;
}
constexpr int prism_to_vtk[6] = {0, 2, 1, 3, 5, 4};

// Appended raw data: each array is a UInt64 byte count followed by the bytes. The offsets are
// laid out first (the XML header names them) and the arrays then written straight from where
// they are (a piece is some ten megabytes: gathering it into one buffer first cost a copy).
class Appended {
 public:
  template <class T>
  std::uint64_t add(const std::vector<T>& v) {
    const std::uint64_t at = size_;
    const std::uint64_t n = v.size() * sizeof(T);
    arrays_.push_back({reinterpret_cast<const char*>(v.data()), n});
    size_ += sizeof n + n;
    return at;
  }
  void write(std::ostream& o) const {
    for (const auto& [data, n] : arrays_) {
      o.write(reinterpret_cast<const char*>(&n), sizeof n);
      o.write(data, static_cast<std::streamsize>(n));
    }
  }

 private:
  std::vector<std::pair<const char*, std::uint64_t>> arrays_;
  std::uint64_t size_ = 0;
};

void data_array(std::ostream& o, const char* type, const char* name, int components, std::uint64_t offset) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
    << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
}

struct FieldSpec {
  const char* name;
  const char* type;
  int components;
};
constexpr FieldSpec cell_fields[] = {{"density", "Float64", 1},  {"velocity", "Float64", 3}, {"pressure", "Float64", 1},
                                     {"Mach", "Float64", 1},     {"Q_criterion", "Float64", 1}, {"rank", "Int32", 1},
                                     {"zone", "Int32", 1}};

}  // namespace

void write_vtu_piece(const std::filesystem::path& file, const Mesh& mesh, const GridGeometry& geo, double length_m,
                     const CellOutput& out) {
  const CellIdx n = mesh.n_owned;
  std::vector<double> points(3 * std::size_t{mesh.n_nodes()});
  for (NodeIdx v = 0; v < mesh.n_nodes(); ++v)
    points[3 * v] = length_m * geo.nodes.x[v], points[3 * v + 1] = length_m * geo.nodes.y[v],
    points[3 * v + 2] = length_m * geo.nodes.z[v];
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  connectivity.reserve(mesh.cells.node_offset[n]), offsets.reserve(n), types.reserve(n);
  for (CellIdx c = 0; c < n; ++c) {
    const std::uint32_t b = mesh.cells.node_offset[c], e = mesh.cells.node_offset[c + 1];
    const bool prism = mesh.cells.shape[c] == CellShape::prism;
    for (std::uint32_t k = b; k < e; ++k) connectivity.push_back(mesh.cells.nodes[prism ? b + prism_to_vtk[k - b] : k]);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(vtk_type(mesh.cells.shape[c]));
  }
  const std::vector<std::int32_t> rank(n, out.rank);
  std::vector<std::int32_t> zone(n, 0);  // Mesh::zones index of each cell
  for (CellIdx c = 0; c < n && c < mesh.cells.zone.size(); ++c) zone[c] = mesh.cells.zone[c];

  Appended a;
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\""
    << mesh.n_nodes() << "\" NumberOfCells=\"" << n << "\">\n      <Points>\n";
  data_array(x, "Float64", "Points", 3, a.add(points));
  x << "      </Points>\n      <Cells>\n";
  data_array(x, "Int64", "connectivity", 1, a.add(connectivity));
  data_array(x, "Int64", "offsets", 1, a.add(offsets));
  data_array(x, "UInt8", "types", 1, a.add(types));
  x << "      </Cells>\n      <CellData Scalars=\"density\" Vectors=\"velocity\">\n";
  data_array(x, "Float64", "density", 1, a.add(out.density));
  data_array(x, "Float64", "velocity", 3, a.add(out.velocity));
  data_array(x, "Float64", "pressure", 1, a.add(out.pressure));
  data_array(x, "Float64", "Mach", 1, a.add(out.mach));
  data_array(x, "Float64", "Q_criterion", 1, a.add(out.q_criterion));
  data_array(x, "Int32", "rank", 1, a.add(rank));
  data_array(x, "Int32", "zone", 1, a.add(zone));
  x << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  std::ofstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  const std::string head = x.str();
  f.write(head.data(), static_cast<std::streamsize>(head.size()));
  a.write(f);
  f << "\n  </AppendedData>\n</VTKFile>\n";
  if (!f) throw std::runtime_error("failed writing " + file.string());
}

void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces) {
  std::ofstream f(file);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n    <PPoints>\n"
       "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n"
       "    <PCellData Scalars=\"density\" Vectors=\"velocity\">\n";
  for (const FieldSpec& s : cell_fields)
    f << "      <PDataArray type=\"" << s.type << "\" Name=\"" << s.name << "\" NumberOfComponents=\"" << s.components
      << "\"/>\n";
  f << "    </PCellData>\n";
  for (const std::string& p : pieces) f << "    <Piece Source=\"" << p << "\"/>\n";
  f << "  </PUnstructuredGrid>\n</VTKFile>\n";
}

void PvdSeries::add(double time_s, const std::string& relative_file) {
  entries_.emplace_back(time_s, relative_file);
  const std::filesystem::path tmp = file_.string() + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
    for (const auto& [t, name] : entries_)
      f << "    <DataSet timestep=\"" << std::setprecision(17) << t << "\" part=\"0\" file=\"" << name << "\"/>\n";
    f << "  </Collection>\n</VTKFile>\n";
  }
  std::filesystem::rename(tmp, file_);  // a reader never sees half a file
}

}  // namespace flightsim::solver
