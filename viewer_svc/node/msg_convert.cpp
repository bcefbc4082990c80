// SPDX-License-Identifier: MIT
#include "viewer_svc/node/msg_convert.hpp"

#include "util/half_float.hpp"

#include <algorithm>
#include <cmath>

namespace flightsim::viewer {
namespace {
Vec3 v3(const msg::Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

BodySample from_msg(const msg::State& s) {
  BodySample b;
  b.step = s.step();
  b.time_s = s.time_s();
  b.position_m = v3(s.position_m());
  b.velocity_m_s = v3(s.velocity_m_s());
  b.attitude = {s.attitude().w(), s.attitude().x(), s.attitude().y(), s.attitude().z()};
  b.body_rates_rad_s = v3(s.body_rates_rad_s());
  return b;
}

RotorSample from_msg(const msg::RotorCmd& c) {
  RotorSample r;
  r.step = c.step();
  r.time_s = c.time_s();
  for (const auto& rc : c.rotors()) {
    r.names.push_back(rc.rotor());
    r.rpm.push_back(rc.rpm());
    r.stopped.push_back(rc.stopped());
  }
  r.phase = c.telemetry().phase();
  return r;
}

AircraftSurface from_msg(const msg::SurfaceMesh& m) {
  AircraftSurface s;
  s.parts = m.parts();
  s.vertices_m = m.vertices_m();
  s.triangles = m.triangles();
  s.part_of_triangle = m.part_of_triangle();
  return s;
}

std::vector<RotorGeometry> rotors_from_msg(const msg::RunInfo& info) {
  std::vector<RotorGeometry> rotors;
  for (const auto& r : info.rotors()) rotors.push_back({r.name(), v3(r.hub_body_m()), v3(r.axis_body()), r.spin(), r.radius_m(), r.blades()});
  return rotors;
}

msg::FieldSlice to_field_slice(const Lattice& lattice, std::int64_t step, double time_s, int rank, int rank_count,
                               const std::string& lattice_name, int lattice_count) {
  const LatticeGeometry& g = lattice.geometry;
  msg::FieldSlice s;
  s.step(step);
  s.time_s(time_s);
  s.rank(rank);
  s.rank_count(rank_count);
  s.lattice(lattice_name);
  s.lattice_count(lattice_count);
  for (int a = 0; a < 3; ++a) {
    s.origin_m()[a] = g.origin_m[a];
    s.spacing_m()[a] = g.spacing_m[a];
    s.dims()[a] = g.dims[a];
    s.block_begin()[a] = 0;
    s.block_end()[a] = g.dims[a];
  }
  s.block_begin()[2] = g.dims[2] * rank / rank_count;
  s.block_end()[2] = g.dims[2] * (rank + 1) / rank_count;
  for (std::size_t q = 0; q < lattice.names.size(); ++q) {
    const std::vector<float>& values = lattice.values[q];
    msg::QuantisedField field;
    field.quantity(lattice.names[q]);
    const std::size_t begin = g.index(0, 0, s.block_begin()[2]), end = g.index(0, 0, s.block_end()[2]);
    float lo = 0.0f, hi = 0.0f;
    if (begin < end) {
      const auto [mn, mx] = std::minmax_element(values.begin() + static_cast<std::ptrdiff_t>(begin), values.begin() + static_cast<std::ptrdiff_t>(end));
      lo = *mn, hi = *mx;
    }
    field.min(lo);
    field.max(hi);
    field.values().resize(end - begin);
    if (lattice.names[q] == "q_criterion") {  // as the solver sends it (FieldSlice.idl)
      field.encoding(1);
      for (std::size_t i = begin; i < end; ++i) field.values()[i - begin] = util::float_to_half_saturated(values[i]);
    } else {
      const float inv = hi > lo ? 65535.0f / (hi - lo) : 0.0f;
      for (std::size_t i = begin; i < end; ++i) field.values()[i - begin] = static_cast<std::uint16_t>(std::lround((values[i] - lo) * inv));
    }
    s.fields().push_back(std::move(field));
  }
  return s;
}

SceneInputs scene_inputs(std::int64_t step, const CompleteField* field, const FlightHistory& history,
                         const std::vector<RotorGeometry>& rotors, const std::optional<AircraftSurface>& surface,
                         const std::optional<msg::RunInfo>& run_info) {
  SceneInputs in;
  in.step = step;
  in.lattice = field != nullptr ? &field->lattice : nullptr;
  in.planes = field != nullptr ? &field->planes : nullptr;
  in.history = &history;
  in.rotors = &rotors;
  in.surface = surface ? &*surface : nullptr;
  if (run_info && run_info->reference_length_m() > 0.0) in.aircraft_size_m = run_info->reference_length_m();
  return in;
}

}  // namespace flightsim::viewer
