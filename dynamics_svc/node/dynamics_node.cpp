// SPDX-License-Identifier: MIT
#include "dynamics_node.hpp"

#include <cstdio>
#include <fstream>
#include <memory>

#include <spdlog/spdlog.h>

#include "bus/eigen_conversions.hpp"
#include "bus/heartbeat.hpp"
#include "bus/run_stop.hpp"
#include "bus/step_collector.hpp"
#include "bus/step_timeouts.hpp"
#include "bus/writer.hpp"
#include "service/recording_gate.hpp"
#include "util/checkpoint_file.hpp"
#include "util/state_values.hpp"
#include "util/step_csv.hpp"
#include "util/stop_flag.hpp"
#include "dof_constraints.hpp"
#include "frames/euler_angles.hpp"
#include "rigid_body_6dof.hpp"
#include "wrench_sum.hpp"

namespace flightsim::dynamics {
namespace {
using std::chrono::milliseconds;

MassProperties mass_properties(const scenario::Aircraft& a) {
  MassProperties m;
  m.mass_kg = a.mass_kg;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.inertia_kg_m2(i, j) = a.inertia_kg_m2[3 * i + j];
  return m;
}

BodyState initial_state(const scenario::InitialState& init) {
  BodyState s;
  s.position_m = {init.position_m[0], init.position_m[1], init.position_m[2]};
  s.velocity_m_s = {init.velocity_m_s[0], init.velocity_m_s[1], init.velocity_m_s[2]};
  s.attitude = frames::from_euler_angles({init.roll_rad, init.pitch_rad, init.yaw_rad});
  s.body_rates_rad_s = {init.body_rates_rad_s[0], init.body_rates_rad_s[1], init.body_rates_rad_s[2]};
  s.acceleration_m_s2.setZero();
  s.angular_acceleration_rad_s2.setZero();
  return s;
}

DofConstraints constraints(const scenario::DynamicsConfig& d) {
  DofConstraints c;
  for (std::size_t k = 0; k < 6; ++k) c.mode[k] = d.dofs[k] == scenario::DofMode::fixed ? DofMode::fixed : DofMode::free;
  return c;
}

// The mission's DOF modes for step n → n+1, from rotor_cmd(n) (x, y, z, roll, yaw, pitch).
DofConstraints mission_constraints(const msg::RotorCmd& cmd) {
  DofConstraints c;
  for (std::size_t k = 0; k < 6; ++k) {
    const msg::DofCommand& d = cmd.dofs()[k];
    c.mode[k] = d.mode() == msg::DOF_FIXED ? DofMode::fixed : d.mode() == msg::DOF_PRESCRIBED ? DofMode::prescribed : DofMode::free;
    c.prescribed_rate[k] = d.rate();
  }
  return c;
}

msg::State to_msg(const BodyState& s) {
  msg::State out;
  out.step(s.step);
  out.time_s(s.time_s);
  out.position_m(bus::to_msg(s.position_m));
  out.velocity_m_s(bus::to_msg(s.velocity_m_s));
  out.attitude(bus::to_msg(s.attitude));
  out.body_rates_rad_s(bus::to_msg(s.body_rates_rad_s));
  out.acceleration_m_s2(bus::to_msg(s.acceleration_m_s2));
  out.angular_acceleration_rad_s2(bus::to_msg(s.angular_acceleration_rad_s2));
  return out;
}

// The state history as CSV, every value with 17 significant digits (round-trips exactly,
// so two runs can be compared bit for bit).
class TrajectoryFile {
 public:
  // append: a resumed flight, the file already cut back to its checkpoint.
  TrajectoryFile(const std::filesystem::path& path, bool append)
      : out_(path, append ? std::ios::app : std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    if (append) return;
    out_ << "step,time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,qw,qx,qy,qz,p_rad_s,r_rad_s,q_rad_s,"
            "roll_deg,pitch_deg,yaw_deg\n";
  }
  // To the OS: the rows up to a checkpoint must outlive a crash of this process (resume cuts back to them).
  void flush() { out_.flush(); }
  void write(const BodyState& s) {
    const frames::EulerAngles e = frames::euler_angles(s.attitude);
    constexpr double deg = 180.0 / 3.14159265358979323846;
    char line[640];
    std::snprintf(line, sizeof line,
                  "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g,%.17g,%.17g\n",
                  static_cast<long long>(s.step), s.time_s, s.position_m.x(), s.position_m.y(), s.position_m.z(),
                  s.velocity_m_s.x(), s.velocity_m_s.y(), s.velocity_m_s.z(), s.attitude.w(), s.attitude.x(),
                  s.attitude.y(), s.attitude.z(), s.body_rates_rad_s.x(), s.body_rates_rad_s.y(),
                  s.body_rates_rad_s.z(), e.roll_rad * deg, e.pitch_rad * deg, e.yaw_rad * deg);
    out_ << line;
  }

 private:
  std::ofstream out_;
};
// dynamics_svc's part of a checkpoint: the state it reached (the integrator is one-step: the
// state is its whole history; the DOF modes come with every rotor_cmd or from the scenario).
std::vector<double> state_values(const BodyState& s) {
  std::vector<double> v;
  util::StateWriter out{v};
  for (const Eigen::Vector3d* x : {&s.position_m, &s.velocity_m_s}) out.put(std::span<const double>(x->data(), 3));
  out.put(std::span<const double>(s.attitude.coeffs().data(), 4));
  for (const Eigen::Vector3d* x : {&s.body_rates_rad_s, &s.acceleration_m_s2, &s.angular_acceleration_rad_s2})
    out.put(std::span<const double>(x->data(), 3));
  return v;
}

BodyState state_of(const util::ServiceCheckpoint& c, const std::filesystem::path& file) {
  BodyState s;
  s.step = c.step;
  s.time_s = c.time_s;
  util::StateReader in{c.values};
  for (Eigen::Vector3d* x : {&s.position_m, &s.velocity_m_s}) in.take(std::span<double>(x->data(), 3));
  in.take(std::span<double>(s.attitude.coeffs().data(), 4));
  for (Eigen::Vector3d* x : {&s.body_rates_rad_s, &s.acceleration_m_s2, &s.angular_acceleration_rad_s2})
    in.take(std::span<double>(x->data(), 3));
  if (!in.done()) throw util::CheckpointError("checkpoint " + file.string() + " holds more than a body state");
  return s;
}

std::filesystem::path checkpoint_file(const NodeOptions& o, std::int64_t step) {
  return util::checkpoint_step_dir(util::checkpoint_root(o.out_dir), step) / "dynamics.ckpt";
}

}  // namespace

int run_dynamics_node(const scenario::Scenario& s, const NodeOptions& options) {
  bus::Participant participant({options.domain_id, options.run_id, "dynamics_svc", !options.rejoin});
  bus::Writer<msg::State> state_writer(participant);
  bus::Heartbeat heartbeat(participant);
  std::vector<std::string> ranks;
  for (int r = 0; r < s.solver.ranks; ++r) ranks.push_back("solver_rank_" + std::to_string(r));
  const auto rank_count = static_cast<std::size_t>(s.solver.ranks);
  bus::StepCollector<msg::Forces> forces(participant, ranks, [rank_count](const msg::Forces& f) {
    return f.rank() >= 0 ? static_cast<std::size_t>(f.rank()) : rank_count;
  });
  bus::Writer<msg::Event> events(participant);
  bus::StopListener stop(participant);
  const bool keeps = !options.out_dir.empty();
  const std::uint64_t scenario_hash = keeps ? util::file_hash(options.scenario_file) : 0;
  const std::int64_t checkpoint_every = keeps ? scenario::checkpoint_every_steps(s.run, s.time) : 0;
  const bool resuming = options.resume_at >= 0 || options.rejoin;
  const std::filesystem::path rejoin_point = util::rejoin_point_file(util::checkpoint_root(options.out_dir), "dynamics_svc");
  // Read before anything is written: a missing or damaged checkpoint changes nothing.
  BodyState state = initial_state(s.initial);
  if (resuming) {
    const std::filesystem::path file = options.rejoin ? rejoin_point : checkpoint_file(options, options.resume_at);
    state = state_of(util::read_service_checkpoint(file, scenario_hash, options.rejoin ? util::any_step : options.resume_at), file);
    util::cut_step_csv(options.out_dir / "trajectory.csv", state.step + 1);  // its row of state(K) stays
    if (options.rejoin) spdlog::info("rejoining the run at step {} (t = {:.6g} s)", state.step, state.time_s);
  }
  std::unique_ptr<TrajectoryFile> trajectory;
  if (keeps) trajectory = std::make_unique<TrajectoryFile>(options.out_dir / "trajectory.csv", resuming);
  const auto save = [&](const BodyState& st) {
    if (trajectory) trajectory->flush();
    util::write_service_checkpoint(checkpoint_file(options, st.step), {scenario_hash, st.step, st.time_s, state_values(st)});
  };
  // After the state is out and its row written: a restart of this process alone goes on from here.
  std::unique_ptr<util::RejoinPointWriter> rejoin_points;
  if (keeps && options.rejoin_points) rejoin_points = std::make_unique<util::RejoinPointWriter>(rejoin_point);
  const auto mark_rejoin_point = [&](const BodyState& st) {
    if (!rejoin_points) return;
    trajectory->flush();
    rejoin_points->write({scenario_hash, st.step, st.time_s, state_values(st)});
  };

  // With a mission, control_svc decides the DOF modes per phase and sends them with
  // rotor_cmd(n), published as soon as it has state(n): waiting for it adds no cycle, and
  // the modes follow the phase from the very step it starts (bit-reproducible). Without
  // one, rotor_cmd is only waited for at the end: dynamics_svc leaves after control_svc has
  // answered the last state, so no reader of the state is left without it (a replay of
  // recorded forces runs far ahead of control_svc).
  const bool follow_mission = !s.mission.phases.empty();
  bus::StepCollector<msg::RotorCmd> commands(participant, {"control_svc"}, [](const msg::RotorCmd&) { return 0u; });
  const RigidBody6Dof body(mass_properties(s.aircraft), s.dynamics.gravity_m_s2);
  DofConstraints dofs = constraints(s.dynamics);
  service::wait_for_run_readers(state_writer, s);
  state_writer.write(to_msg(state));
  if (trajectory && !resuming) trajectory->write(state);
  mark_rejoin_point(state);
  spdlog::info("published state of step {}; waiting for forces from {} ranks", state.step, s.solver.ranks);

  const bus::StepTimeouts timeouts = bus::step_timeouts(s.bus.startup_timeout_s, s.bus.peer_timeout_s, state.step);
  std::vector<Wrench> parts(rank_count);
  for (std::int64_t n = state.step; n < s.time.steps; ++n) {
    heartbeat.beat("running", n);
    // Asked to stop (on the bus, or by a signal that every process of the run got): the state
    // this step produces is the last, announced before it goes out.
    const bool stopping = n + 1 < s.time.steps && (stop.requested() || util::stop_requested());
    const std::vector<msg::Forces> received = forces.wait(n, timeouts.for_step(n));
    for (std::size_t r = 0; r < rank_count; ++r) {
      Wrench w{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      for (const auto& part : received[r].parts()) {
        w.force_inertial_n += bus::to_eigen(part.force_inertial_n());
        w.moment_body_nm += bus::to_eigen(part.moment_body_nm());
      }
      parts[r] = w;
    }
    if (follow_mission) dofs = mission_constraints(commands.wait(n, timeouts.for_step(n)).front());
    state = body.step(state, sum_in_order(parts), s.time.dt_s, dofs);
    if (stopping && !bus::announce_stop(events, state.step, state.time_s, timeouts.for_step(n)))
      spdlog::warn("not every process acknowledged the stop at step {}", state.step);
    state_writer.write(to_msg(state));
    if (trajectory) trajectory->write(state);
    if (keeps && (stopping || (checkpoint_every > 0 && state.step % checkpoint_every == 0 && state.step < s.time.steps)))
      save(state);
    mark_rejoin_point(state);
    if (stopping) {
      heartbeat.beat("stopped", state.step);
      spdlog::info("stopped at step {} (t = {:.6g} s) as asked, its checkpoint written", state.step, state.time_s);
      state_writer.wait_for_acknowledgments(milliseconds(2000));
      return 0;
    }
    if (!follow_mission) commands.discard_before(n);
  }
  (void)commands.wait(s.time.steps, timeouts.for_step(s.time.steps));
  heartbeat.beat("done", s.time.steps);
  spdlog::info("flight done: {} steps, t = {:.6g} s, position ({:.6g}, {:.6g}, {:.6g}) m", s.time.steps,
               state.time_s, state.position_m.x(), state.position_m.y(), state.position_m.z());
  state_writer.wait_for_acknowledgments(milliseconds(2000));
  return 0;
}

}  // namespace flightsim::dynamics
