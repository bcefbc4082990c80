// SPDX-License-Identifier: MIT
#include "flight/flow_flight_setup.hpp"

namespace flightsim::solver {

SchemeParams scheme_of(const scenario::EulerConfig& e) {
  SchemeParams p;
  switch (e.reconstruction) {
    case scenario::Reconstruction::limited: p.reconstruction = Reconstruction::limited; break;
    case scenario::Reconstruction::unlimited: p.reconstruction = Reconstruction::unlimited; break;
    case scenario::Reconstruction::first_order: p.reconstruction = Reconstruction::first_order; break;
  }
  switch (e.gradients) {
    case scenario::Gradients::least_squares: p.gradients = GradientScheme::least_squares; break;
    case scenario::Gradients::least_squares_nodes: p.gradients = GradientScheme::least_squares_nodes; break;
    case scenario::Gradients::green_gauss: p.gradients = GradientScheme::green_gauss; break;
    case scenario::Gradients::green_gauss_lsq_corrected: p.gradients = GradientScheme::green_gauss_lsq_corrected; break;
  }
  p.limiter = {.kind = e.limiter == scenario::Limiter::venkatakrishnan ? LimiterKind::venkatakrishnan
                                                                     : LimiterKind::barth_jespersen,
               .k = e.limiter_k};
  return p;
}

FlowFlightSetup flow_flight_setup(const scenario::Scenario& s, const std::filesystem::path& out_dir, FieldSink field_sink) {
  const ReferenceScales scales{.length_m = s.aircraft.reference_length_m};
  const scenario::EulerConfig& e = s.solver.euler;
  FlowFlightSetup setup{.scales = scales, .dt = scales.time_to_nondim(s.time.dt_s)};
  const Primitive still = {1.0, scales.speed_to_nondim(s.wind.velocity_m_s[0]),
                           scales.speed_to_nondim(s.wind.velocity_m_s[1]),
                           scales.speed_to_nondim(s.wind.velocity_m_s[2]), scales.p_inf()};
  setup.initial_flow = [still](double, double, double) { return still; };
  setup.make_rotors = [&s, scales](FlowRun& run, const RigidPose& body) {
    return make_rotor_model({.scenario = s, .scales = scales, .run = run, .body = body});
  };
  for (const scenario::RotorSpec& r : s.aircraft.rotors) setup.rotor_names.push_back(r.name);
  setup.output_every = e.output_every;
  if (!out_dir.empty()) {
    setup.checkpoint_dir = out_dir / "checkpoints";  // the whole run's: step_<n>/, every process its part
    setup.rotor_loads_csv = out_dir / "rotor_loads.csv";
    setup.airframe_loads_csv = out_dir / "airframe_loads.csv";
    setup.timing_json = out_dir / "solver_timing.json";
  }
  if (s.output.field_every > 0) {
    const auto& o = s.output;
    const Vec3 lo{scales.length_to_nondim(o.field_origin_m[0]), scales.length_to_nondim(o.field_origin_m[1]),
                  scales.length_to_nondim(o.field_origin_m[2])};
    const Vec3 sp{scales.length_to_nondim(o.field_spacing_m[0]), scales.length_to_nondim(o.field_spacing_m[1]),
                  scales.length_to_nondim(o.field_spacing_m[2])};
    FieldLattices f{.volume = {lo, sp, {o.field_dims[0], o.field_dims[1], o.field_dims[2]}}, .every = o.field_every,
                    .sink = std::move(field_sink)};
    for (const scenario::FieldPlane& p : o.field_planes)
      f.planes.push_back(plane_lattice(f.volume, p.normal_axis, scales.length_to_nondim(p.offset_m), p.dims));
    setup.fields = std::move(f);
  }
  return setup;
}

}  // namespace flightsim::solver
