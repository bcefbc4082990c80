// SPDX-License-Identifier: MIT
#include "flight/flow_flight.hpp"

#include "flight/body_motion.hpp"
#include "flight/part_loads.hpp"
#include "flight/rotor_commands.hpp"

#include "util/step_csv.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <string>

namespace flightsim::solver {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the time since `since` to `bucket` and restarts the clock.
void add(double& bucket, Clock::time_point& since) {
  const auto now = Clock::now();
  bucket += std::chrono::duration<double>(now - since).count();
  since = now;
}

// Each rotor's whole load from this rank's parts (collective): force, moment and in-plane force
// summed over the ranks, and thrust and torque too when they are per rank.
std::vector<RotorLoad> summed_over_ranks(std::span<const RotorLoad> loads, Exchange* exchange, bool scalars_per_rank) {
  std::vector<RotorLoad> out(loads.begin(), loads.end());
  if (!exchange || out.empty()) return out;
  constexpr std::size_t width = 11;
  std::vector<double> sums(width * out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const RotorLoad& l = out[i];
    const double row[width] = {l.force_body.x,   l.force_body.y,   l.force_body.z,   l.moment_body.x,
                               l.moment_body.y,  l.moment_body.z,  l.inplane_body.x, l.inplane_body.y,
                               l.inplane_body.z, l.thrust,         l.torque};
    std::copy(row, row + width, sums.begin() + static_cast<std::ptrdiff_t>(width * i));
  }
  exchange->sum(sums);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* r = &sums[width * i];
    RotorLoad& l = out[i];
    l.force_body = {r[0], r[1], r[2]}, l.moment_body = {r[3], r[4], r[5]}, l.inplane_body = {r[6], r[7], r[8]};
    if (scalars_per_rank) l.thrust = r[9], l.torque = r[10];
  }
  return out;
}

}  // namespace

FlowFlight::FlowFlight(FlowRun& run, FlowFlightSetup setup)
    : run_(run), setup_(std::move(setup)), rank_(run.rank()) {}

void FlowFlight::start(const BodyState& first) {
  FlowSolver& solver = run_.solver();
  const RigidPose pose = pose_of(first, setup_.scales);
  solver.set_pose(pose);
  solver.set_state(setup_.initial_flow);
  t_ = setup_.scales.time_to_nondim(first.time_s);
  make_rotor_model(pose);
  open_outputs(RotorLoadsCsv::Mode::create);
  if (setup_.output_every > 0) run_.write_output(t_);
}

void FlowFlight::resume(const BodyState& at) {
  if (setup_.checkpoint_dir.empty()) throw CheckpointError("this flight keeps no checkpoints (no output folder)");
  const std::filesystem::path dir = checkpoint_step_dir(setup_.checkpoint_dir, at.step);
  FlowSolver& solver = run_.solver();
  const RigidPose pose = pose_of(at, setup_.scales);
  solver.set_pose(pose);
  make_rotor_model(pose);
  std::vector<double> state;
  const auto read_from = Clock::now();
  t_ = run_.read_checkpoint(dir, &state);
  const double read_s = std::chrono::duration<double>(Clock::now() - read_from).count();
  // The solver counts substeps; the time and the pose say whether this is the state resumed at.
  if (t_ != setup_.scales.time_to_nondim(at.time_s) || solver.pose().translation != pose.translation)
    throw CheckpointError("checkpoint " + dir.string() + " holds t = " + std::to_string(setup_.scales.time_to_si(t_)) +
                          " s, not the state of step " + std::to_string(at.step) + " (t = " + std::to_string(at.time_s) +
                          " s) the flight resumes at");
  StateReader in{state};
  rotors_->restore_state(in);
  if (!in.done()) throw CheckpointError("checkpoint " + dir.string() + ": the rotor model's state is longer than this model's");
  first_command_ = false;
  if (writes_rotor_loads()) util::cut_step_csv(setup_.rotor_loads_csv, at.step);
  if (rank_ == 0 && !setup_.airframe_loads_csv.empty() && std::filesystem::exists(setup_.airframe_loads_csv))
    util::cut_step_csv(setup_.airframe_loads_csv, at.step);
  open_outputs(RotorLoadsCsv::Mode::append);
  if (rank_ == 0)
    spdlog::info("resumed from {} (step {}, t = {:.6g} s), read and applied in {:.3f} s", dir.string(), at.step, at.time_s,
                 read_s);
}

void FlowFlight::make_rotor_model(const RigidPose& pose) {
  rotors_ = setup_.make_rotors(run_, pose);
  if (rank_ == 0) spdlog::info("{}", rotors_->describe());
}

bool FlowFlight::writes_rotor_loads() const {
  return !setup_.rotor_names.empty() && rank_ == 0 && !setup_.rotor_loads_csv.empty();
}

void FlowFlight::open_outputs(RotorLoadsCsv::Mode csv_mode) {
  angles_.assign(setup_.rotor_names.size(), 0.0), tilts_.assign(setup_.rotor_names.size(), 0.0);
  if (writes_rotor_loads()) csv_.emplace(setup_.rotor_loads_csv, setup_.rotor_names, rotors_->samples_inflow(), csv_mode);
  airframe_patches_.clear();
  if (!setup_.airframe_loads_csv.empty()) {
    const Mesh& mesh = run_.mesh();
    const std::span<const int> patch_rotor = rotors_->patch_rotor();
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < mesh.patches.size(); ++k)
      if (mesh.patches[k].kind == BoundaryKind::wall && !(k < patch_rotor.size() && patch_rotor[k] >= 0))
        airframe_patches_.push_back(k), parts.push_back(airframe_part_name(mesh.patches[k].name));
    // A resumed run whose file is gone (an older run folder) starts it again.
    const bool append = csv_mode == RotorLoadsCsv::Mode::append && std::filesystem::exists(setup_.airframe_loads_csv);
    if (rank_ == 0 && !airframe_patches_.empty())
      airframe_csv_.emplace(setup_.airframe_loads_csv, parts,
                            append ? AirframeLoadsCsv::Mode::append : AirframeLoadsCsv::Mode::create);
  }
  if (const auto& f = setup_.fields) {
    sampler_.emplace(run_.mesh(), f->volume, run_.solver().exchange());
    for (const LatticeGeometry& p : f->planes) plane_samplers_.emplace_back(run_.mesh(), p, run_.solver().exchange());
  }
}

std::vector<PartLoad> FlowFlight::loads(const BodyState& now) {
  FlowSolver& solver = run_.solver();
  auto clock = Clock::now();
  if (solver.exchange()) {  // waits for the slowest rank: kept out of the other buckets
    double none = 0.0;
    solver.exchange()->sum(std::span<double>(&none, 1));
  }
  add(timing_.imbalance_s, clock);
  const RigidPose pose = solver.pose();
  const RotorModelLoads l = rotors_->loads(body_motion(now, pose, setup_.scales));
  whole_ = summed_over_ranks(l.rotors, solver.exchange(), rotors_->rotor_scalars_per_rank());
  rotors_->rotor_angles(angles_, tilts_);
  if (csv_ && !whole_.empty()) csv_->write(now.step, now.time_s, angles_, tilts_, whole_, setup_.scales);
  write_airframe_loads(now, l.walls);
  add(timing_.sources_s, clock);
  return part_loads(run_.mesh(), l.walls, rotors_->patch_rotor(), setup_.rotor_names, l.rotors, pose, setup_.scales);
}

void FlowFlight::write_airframe_loads(const BodyState& now, std::span<const PatchForce> walls) {
  if (airframe_patches_.empty()) return;
  const FlowSolver& solver = run_.solver();
  std::vector<double> sums =
      gauge_patch_loads(run_.mesh(), solver.geometry(), walls, airframe_patches_, solver.pose(), setup_.scales);
  if (Exchange* exchange = run_.solver().exchange()) exchange->sum(sums);
  if (airframe_csv_) airframe_csv_->write(now.step, now.time_s, sums);
}

void FlowFlight::observe(const BodyState& now) {
  const auto& f = setup_.fields;
  if (!sampler_ || now.step % f->every != 0) return;
  auto clock = Clock::now();
  FlowSolver& solver = run_.solver();
  const int lattices = 1 + static_cast<int>(plane_samplers_.size());
  const GradientField& gradients = solver.state_gradients();  // once for all lattices (a halo exchange and a pass)
  sampler_->sample(solver.conserved(), solver.gas(), solver.pose(), gradients, solver.zone_poses());
  f->sink(now.step, now.time_s, *sampler_, "volume", lattices);
  for (std::size_t k = 0; k < plane_samplers_.size(); ++k) {
    plane_samplers_[k].sample(solver.conserved(), solver.gas(), solver.pose(), gradients, solver.zone_poses());
    f->sink(now.step, now.time_s, plane_samplers_[k], "plane_" + std::to_string(k), lattices);
  }
  add(timing_.field_s, clock);
}

void FlowFlight::command(const BodyState& now, std::span<const RotorCommand> commands) {
  auto clock = Clock::now();
  const std::vector<DiskCommand> c = disk_commands(commands, setup_.scales);
  rotors_->command(c, body_motion(now, run_.solver().pose(), setup_.scales), first_command_);
  first_command_ = false;
  add(timing_.sources_s, clock);
}

StepReport FlowFlight::advance(const BodyState& /*now*/, const BodyState& next, const StepProgress& progress) {
  auto clock = Clock::now();
  const double t_from = t_;
  t_ = setup_.scales.time_to_nondim(next.time_s);
  InnerStats st;
  try {
    st = rotors_->advance(setup_.dt, run_.solver().pose(), pose_of(next, setup_.scales), t_from, t_, progress);
  } catch (const RunFailure& f) {
    throw StepFailure(f.what());
  }
  add(timing_.solver_s, clock);
  timing_.inner_iterations += st.iterations;
  ++timing_.steps;
  last_step_ = {st.iterations, st.residual_first, st.residual_last};
  return last_step_;
}

void FlowFlight::stepped(const BodyState& now) {
  const std::int64_t n = now.step;
  if (setup_.output_every > 0 && (n % setup_.output_every == 0 || n == setup_.output_also_at)) run_.write_output(t_);
}

void FlowFlight::checkpoint(const BodyState& now) {
  if (setup_.checkpoint_dir.empty()) return;
  auto clock = Clock::now();
  if (csv_) csv_->flush();
  if (airframe_csv_) airframe_csv_->flush();
  const std::int64_t step = now.step;
  std::vector<double> state;
  StateWriter out{state};
  rotors_->save_state(out);
  run_.write_checkpoint(checkpoint_step_dir(setup_.checkpoint_dir, step), t_, state);  // all ranks have written after it
  if (rank_ == 0) prune_checkpoints(setup_.checkpoint_dir, 2);
  add(timing_.checkpoint_s, clock);
  ++timing_.checkpoints;
}

void FlowFlight::finish(double bus_wait_s_per_step) {
  if (rank_ != 0) return;
  const Timing& t = timing_;
  const auto per_step = [&](double total) { return t.steps ? total / static_cast<double>(t.steps) : 0.0; };
  const double inner = t.steps ? double(t.inner_iterations) / static_cast<double>(t.steps) : 0.0;
  spdlog::info("step time split (rank 0, {} steps, {:.2f} inner iterations per step): solver {:.4f} s, rotor "
               "sources {:.4f} s, bus wait {:.4f} s, waiting for the other ranks {:.4f} s, field sampling {:.4f} s per step",
               t.steps, inner, per_step(t.solver_s), per_step(t.sources_s), bus_wait_s_per_step, per_step(t.imbalance_s),
               per_step(t.field_s));
  if (setup_.timing_json.empty()) return;
  std::ofstream out(setup_.timing_json);
  out << "{\"steps\": " << t.steps << ", \"cells\": " << run_.global_cells() << ", \"ranks\": " << run_.ranks()
      << ", \"inner_iterations_per_step\": " << inner << ", \"solver_s_per_step\": " << per_step(t.solver_s)
      << ", \"sources_s_per_step\": " << per_step(t.sources_s) << ", \"bus_wait_s_per_step\": " << bus_wait_s_per_step
      << ", \"rank_wait_s_per_step\": " << per_step(t.imbalance_s)
      << ", \"field_sampling_s_per_step\": " << per_step(t.field_s)
      << ", \"checkpoints\": " << t.checkpoints << ", \"checkpoint_s_per_step\": " << per_step(t.checkpoint_s)
      << ", \"checkpoint_write_s\": " << (t.checkpoints ? t.checkpoint_s / static_cast<double>(t.checkpoints) : 0.0)
      << "}\n";
}

}  // namespace flightsim::solver
