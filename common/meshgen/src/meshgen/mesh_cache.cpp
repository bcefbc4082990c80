// SPDX-License-Identifier: MIT
#include "meshgen/mesh_cache.hpp"

#include "meshgen/gmsh_scope.hpp"

#include <gmsh.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace flightsim::meshgen {

namespace {

constexpr std::string_view stats_marker = "--- stats\n";

std::string gmsh_version() {
  GmshScope scope;
  std::string v;
  gmsh::option::getString("General.Version", v);
  return v;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The recorded statistics after the marker: cells, nodes, seconds, then one "zone NAME N" a line.
bool parse_stats(std::string_view text, MeshStats& st) {
  std::istringstream in{std::string(text)};
  std::string word;
  while (in >> word) {
    if (word == "cells") in >> st.cells;
    else if (word == "nodes") in >> st.nodes;
    else if (word == "seconds") in >> st.seconds;
    else if (word == "zone") {
      ZoneCells z;
      in >> z.zone >> z.cells;
      st.zones.push_back(z);
    } else return false;
  }
  return st.cells > 0;
}

void write_atomically(const std::filesystem::path& target, const std::string& text) {
  const std::filesystem::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, target);
}

}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("FLIGHTSIM_MESH_CACHE"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "flightsim" / "meshes";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "flightsim" / "meshes";
  return std::filesystem::temp_directory_path() / "flightsim-meshes";
}

std::uint64_t fnv1a64(std::string_view text) noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

std::string cache_key_text(const MeshRequest& r) {
  return request_key_text(r) + "gmsh=" + gmsh_version() + "\ngenerator=" + std::to_string(generator_version) + '\n';
}

MeshResult cached_mesh(const MeshRequest& r, const CacheOptions& cache, const GenerateOptions& opt) {
  const std::filesystem::path dir = cache.dir.empty() ? default_cache_dir() : cache.dir;
  const std::string key = cache_key_text(r);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(key)));
  MeshResult res;
  res.hash = hex;
  res.file = dir / (r.name + "-" + std::string(name_of(r.preset)) + "-" + res.hash + ".msh");
  const std::filesystem::path sidecar = res.file.string() + ".key";
  if (std::filesystem::exists(res.file) && std::filesystem::exists(sidecar)) {
    const std::string text = read_text(sidecar);
    const auto at = text.find(stats_marker);
    if (at != std::string::npos && text.compare(0, at, key) == 0 &&
        parse_stats(std::string_view(text).substr(at + stats_marker.size()), res.stats)) {
      res.from_cache = true;
      return res;
    }
  }
  std::filesystem::create_directories(dir);
  const std::filesystem::path tmp = dir / (".tmp-" + res.hash + "-" + std::to_string(::getpid()) + ".msh");
  res.stats = generate_mesh(r, tmp, opt);
  std::filesystem::rename(tmp, res.file);
  std::ostringstream side;
  side << key << stats_marker << "cells " << res.stats.cells << "\nnodes " << res.stats.nodes << "\nseconds "
       << res.stats.seconds << '\n';
  for (const ZoneCells& z : res.stats.zones) side << "zone " << z.zone << ' ' << z.cells << '\n';
  write_atomically(sidecar, side.str());
  return res;
}

}  // namespace flightsim::meshgen
