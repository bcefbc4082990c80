// SPDX-License-Identifier: MIT
#include "bridge/solver_bus.hpp"

#include "bus/eigen_conversions.hpp"
#include "scenario/to_resolved_yaml.hpp"
#include "service/recording_gate.hpp"
#include "util/half_float.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace flightsim::solver {

namespace {
msg::Vec3 to_msg(const Vec3& v) {
  msg::Vec3 m;
  m.x(v.x), m.y(v.y), m.z(v.z);
  return m;
}
Vec3 from_msg(const msg::Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

SolverBus::SolverBus(const scenario::Scenario& s, int domain_id, const std::string& run_id, int rank, int ranks)
    : rank_(rank),
      ranks_(ranks),
      participant_({domain_id, run_id, "solver_rank_" + std::to_string(rank)}),
      forces_(participant_),
      heartbeat_(participant_),
      states_(participant_, {"dynamics_svc"}, [](const msg::State&) { return 0u; }),
      commands_(participant_, {"control_svc"}, [](const msg::RotorCmd&) { return 0u; }),
      stop_(participant_),
      timeouts_(bus::step_timeouts(s.bus.startup_timeout_s, s.bus.peer_timeout_s)) {
  // Announced with the others at start-up, so that readers (the viewer, the recorder) have
  // matched before the first slice, not while the lock-step topics are flowing. The fixture
  // has no flow to sample.
  if (s.output.field_every > 0 && s.solver.model != scenario::SolverModel::fixture) field_.emplace(participant_);
}

void SolverBus::publish_run_info(const scenario::Scenario& s, const std::string& run_id, std::size_t surface_triangles,
                                 const std::string& rotor_model) {
  msg::RunInfo info;
  info.run_id(run_id);
  info.scenario_name(s.name);
  info.scenario_text(scenario::to_resolved_yaml(s));
  info.reference_length_m(s.aircraft.reference_length_m);
  info.reference_density_kg_m3(ReferenceScales{}.rho_kg_m3);
  info.reference_speed_of_sound_m_s(ReferenceScales{}.c_m_s);
  info.dt_s(s.time.dt_s);
  info.steps(s.time.steps);
  info.rank_count(ranks_);
  info.mass_kg(s.aircraft.mass_kg);
  for (int k = 0; k < 9; ++k) info.inertia_kg_m2()[k] = s.aircraft.inertia_kg_m2[k];
  for (const scenario::RotorSpec& r : s.aircraft.rotors) {
    msg::RotorInfo ri;
    ri.name(r.name);
    ri.hub_body_m().x(r.hub_m[0]), ri.hub_body_m().y(r.hub_m[1]), ri.hub_body_m().z(r.hub_m[2]);
    ri.axis_body().x(r.axis[0]), ri.axis_body().y(r.axis[1]), ri.axis_body().z(r.axis[2]);
    ri.spin(r.spin);
    ri.radius_m(r.radius_m);
    ri.blades(r.blades);
    ri.model(rotor_model);
    info.rotors().push_back(ri);
  }
  info.surface_triangles(static_cast<std::uint32_t>(surface_triangles));
  run_info_.emplace(participant_);
  run_info_->write(info);
}

void SolverBus::publish_surface(const WallSurface& surface, double length_m) {
  msg::SurfaceMesh m;
  m.parts(surface.parts);
  m.vertices_m().reserve(surface.vertices.size());
  for (double v : surface.vertices) m.vertices_m().push_back(static_cast<float>(v * length_m));
  m.triangles(surface.triangles);
  m.part_of_triangle(surface.part_of_triangle);
  surface_.emplace(participant_);
  surface_->write(m);
}

void SolverBus::wait_for_run_readers(const scenario::Scenario& s) { service::wait_for_run_readers(forces_, s); }

void SolverBus::publish_forces(std::int64_t step, double time_s, std::span<const PartLoad> parts) {
  msg::Forces f;
  f.step(step);
  f.time_s(time_s);
  f.rank(rank_);
  f.rank_count(ranks_);
  for (const PartLoad& p : parts) {
    msg::PartLoad part;
    part.part(p.part);
    part.force_inertial_n(to_msg(p.force_inertial_n));
    part.moment_inertial_nm(to_msg(p.moment_inertial_nm));
    part.force_body_n(to_msg(p.force_body_n));
    part.moment_body_nm(to_msg(p.moment_body_nm));
    f.parts().push_back(part);
  }
  forces_.write(f);
}

void SolverBus::publish_field(std::int64_t step, double time_s, const LatticeSampler& sampler,
                              const ReferenceScales& scales, const std::string& lattice, int lattice_count) {
  if (!field_) field_.emplace(participant_);
  const LatticeGeometry& g = sampler.geometry();
  const auto [z0, z1] = sampler.slab();
  msg::FieldSlice f;
  f.step(step);
  f.time_s(time_s);
  f.rank(rank_);
  f.rank_count(ranks_);
  f.lattice(lattice);
  f.lattice_count(lattice_count);
  const double l = scales.length_m;
  f.origin_m({float(l * g.origin.x), float(l * g.origin.y), float(l * g.origin.z)});
  f.spacing_m({float(l * g.spacing.x), float(l * g.spacing.y), float(l * g.spacing.z)});
  f.dims({g.dims[0], g.dims[1], g.dims[2]});
  f.block_begin({0, 0, z0});
  f.block_end({g.dims[0], g.dims[1], z1});
  const std::size_t n = g.size(), plane = static_cast<std::size_t>(g.dims[0]) * g.dims[1];
  const std::size_t begin = plane * static_cast<std::size_t>(z0), end = plane * static_cast<std::size_t>(z1);
  for (std::size_t k = 0; k < LatticeSampler::quantities.size(); ++k) {
    const double scale = k <= 3 ? scales.c_m_s : 1.0;  // speed, u, v, w in m/s
    const double* v = sampler.values().data() + k * n;
    double lo = begin < end ? v[begin] : 0.0, hi = lo;  // an empty slab (a plane's other ranks) sends no values
    for (std::size_t p = begin; p < end; ++p) lo = std::min(lo, v[p]), hi = std::max(hi, v[p]);
    msg::QuantisedField q;
    q.quantity(LatticeSampler::quantities[k]);
    q.min(float(scale * lo));
    q.max(float(scale * hi));
    q.values().resize(end - begin);
    // The Q-criterion spans decades (a few spiky cells set its range): half floats keep the
    // small values that its isosurfaces are drawn at; the others are linear in their range.
    if (std::string_view(LatticeSampler::quantities[k]) == "q_criterion") {
      q.encoding(1);
      for (std::size_t p = begin; p < end; ++p) q.values()[p - begin] = util::float_to_half_saturated(static_cast<float>(scale * v[p]));
    } else {
      const double inv = hi > lo ? 65535.0 / (hi - lo) : 0.0;
      for (std::size_t p = begin; p < end; ++p)
        q.values()[p - begin] = static_cast<std::uint16_t>(std::lround((v[p] - lo) * inv));
    }
    f.fields().push_back(std::move(q));
  }
  field_->write(f);
}

msg::State SolverBus::wait_state(std::int64_t step) { return states_.wait(step, timeouts_.for_step(step)).front(); }
msg::RotorCmd SolverBus::wait_rotor_cmd(std::int64_t step) {
  return commands_.wait(step, timeouts_.for_step(step)).front();
}
void SolverBus::beat(const std::string& state, std::int64_t step, const std::string& detail) {
  heartbeat_.beat(state, step, detail);
}
void SolverBus::flush() { forces_.wait_for_acknowledgments(std::chrono::milliseconds(2000)); }

BodyState body_state_of(const msg::State& s) {
  return {.step = s.step(), .time_s = s.time_s(), .position_m = from_msg(s.position_m()),
          .attitude = {s.attitude().w(), s.attitude().x(), s.attitude().y(), s.attitude().z()},
          .velocity_m_s = from_msg(s.velocity_m_s()), .rates_rad_s = from_msg(s.body_rates_rad_s())};
}

std::vector<RotorCommand> rotor_commands_of(const msg::RotorCmd& cmd, const scenario::Aircraft& aircraft) {
  std::vector<RotorCommand> out;
  for (const scenario::RotorSpec& r : aircraft.rotors) {
    out.push_back({.rpm = r.hover_rpm, .collective_rad = r.collective_rad});
    for (const msg::RotorCommand& c : cmd.rotors())
      if (c.rotor() == r.name)
        out.back() = {.rpm = c.rpm(), .collective_rad = c.collective_rad(), .cyclic_lateral_rad = c.cyclic_lateral_rad(),
                      .cyclic_longitudinal_rad = c.cyclic_longitudinal_rad(), .tilt_rad = c.tilt_rad(),
                      .stopped = c.stopped()};
  }
  return out;
}

std::string rotor_model_name(const scenario::Scenario& s) {
  return s.solver.rotor_model == scenario::RotorModel::actuator_disk ? "actuator_disk" : "resolved";
}

}  // namespace flightsim::solver
