// SPDX-License-Identifier: MIT
#include "control_node.hpp"

#include <functional>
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
#include "control_csv.hpp"
#include "flight_controller.hpp"
#include "flight_plots.hpp"
#include "open_loop_law.hpp"

namespace flightsim::control {
namespace {
using std::chrono::milliseconds;


msg::RotorCommand to_msg(const RotorSetpoint& sp) {
  msg::RotorCommand rc;
  rc.rotor(sp.rotor);
  rc.rpm(sp.rpm);
  rc.collective_rad(sp.collective_rad);
  rc.cyclic_lateral_rad(sp.cyclic_lateral_rad);
  rc.cyclic_longitudinal_rad(sp.cyclic_longitudinal_rad);
  rc.tilt_rad(sp.tilt_rad);
  rc.stopped(sp.stopped);
  return rc;
}

msg::NamedValue named(const std::string& name, double value) {
  msg::NamedValue v;
  v.name(name);
  v.value(value);
  return v;
}

msg::RotorCmd open_loop_msg(std::int64_t step, double time_s, const std::vector<RotorSetpoint>& setpoints) {
  msg::RotorCmd cmd;
  cmd.step(step);
  cmd.time_s(time_s);
  for (const auto& sp : setpoints) {
    cmd.rotors().push_back(to_msg(sp));
    cmd.telemetry().manipulated().push_back(named(sp.rotor + ".rpm", sp.rpm));
  }
  cmd.telemetry().phase("open_loop");
  return cmd;
}

msg::RotorCmd closed_loop_msg(std::int64_t step, double time_s, const ControlOutput& out) {
  msg::RotorCmd cmd;
  cmd.step(step);
  cmd.time_s(time_s);
  for (const auto& sp : out.rotors) cmd.rotors().push_back(to_msg(sp));
  auto& t = cmd.telemetry();
  t.phase(out.phase);
  for (const auto& v : out.targets) t.targets().push_back(named(v.name, v.value));
  for (const auto& v : out.errors) t.errors().push_back(named(v.name, v.value));
  for (const auto& v : out.manipulated) t.manipulated().push_back(named(v.name, v.value));
  for (std::size_t k = 0; k < 6; ++k) {
    msg::DofCommand& d = cmd.dofs()[k];
    d.mode(out.dofs[k] == scenario::DofMode::fixed        ? msg::DOF_FIXED
           : out.dofs[k] == scenario::DofMode::prescribed ? msg::DOF_PRESCRIBED
                                                           : msg::DOF_FREE);
    d.rate(out.prescribed[k]);
  }
  return cmd;
}

VehicleState to_domain(const msg::State& st) {
  VehicleState v;
  v.step = st.step();
  v.time_s = st.time_s();
  v.position_m = bus::to_eigen(st.position_m());
  v.velocity_m_s = bus::to_eigen(st.velocity_m_s());
  v.attitude = bus::to_eigen(st.attitude());
  v.body_rates_rad_s = bus::to_eigen(st.body_rates_rad_s());
  v.acceleration_m_s2 = bus::to_eigen(st.acceleration_m_s2());
  return v;
}

// Σ over ranks in rank order, then parts in order (deterministic, as dynamics_svc sums).
MeasuredLoad sum_load(const std::vector<msg::Forces>& ranks) {
  MeasuredLoad load;
  for (const auto& f : ranks) {
    for (const auto& part : f.parts()) {
      load.force_inertial_n += bus::to_eigen(part.force_inertial_n());
      load.moment_body_nm += bus::to_eigen(part.moment_body_nm());
    }
  }
  return load;
}

// control_svc's part of the run's checkpoints (control.ckpt beside the others of step n): the
// controller's state before it answers state(n); an open-loop law has none. The rejoin point is
// the same state, written after every answer (tagged with the next step) when asked.
class ControlCheckpoints {
 public:
  ControlCheckpoints(const scenario::Scenario& s, const NodeOptions& o)
      : o_(o), keeps_(!o.out_dir.empty()), hash_(keeps_ ? util::file_hash(o.scenario_file) : 0),
        every_(keeps_ ? scenario::checkpoint_every_steps(s.run, s.time) : 0), steps_(s.time.steps),
        rejoin_point_(util::rejoin_point_file(util::checkpoint_root(o.out_dir), "control_svc")) {
    // Read before anything is written: a missing or damaged file changes nothing.
    if (o.rejoin) {
      rejoined_ = util::read_service_checkpoint(rejoin_point_, hash_, util::any_step);
      spdlog::info("rejoining the run at step {}", rejoined_.step);
    }
  }

  [[nodiscard]] std::int64_t first_step() const noexcept {
    return o_.rejoin ? rejoined_.step : o_.resume_at >= 0 ? o_.resume_at : 0;
  }
  [[nodiscard]] bool resuming() const noexcept { return o_.resume_at >= 0 || o_.rejoin; }
  // The state saved at the step resumed from.
  [[nodiscard]] std::vector<double> resumed_state() const {
    return o_.rejoin ? rejoined_.values : util::read_service_checkpoint(file(o_.resume_at), hash_, o_.resume_at).values;
  }
  // Before state(n) is answered: saves when n is a checkpoint step or the run stops at n (a
  // rejoined service writes its first one again: it may have died before it).
  void at_step(std::int64_t n, double time_s, bool stopping, const std::function<std::vector<double>()>& state) const {
    if (!keeps_) return;
    if (stopping || (every_ > 0 && n > 0 && n < steps_ && n % every_ == 0 && !(o_.resume_at >= 0 && n == first_step())))
      util::write_service_checkpoint(file(n), {hash_, n, time_s, state()});
  }
  // After state(n) is answered (rotor_cmd, events and the CSV row out): a restart of this
  // service alone goes on from step n + 1 with this state.
  void mark_rejoin_point(std::int64_t n, double time_s, const std::function<std::vector<double>()>& state) {
    if (!keeps_ || !o_.rejoin_points) return;
    if (!rejoin_writer_) rejoin_writer_ = std::make_unique<util::RejoinPointWriter>(rejoin_point_);
    rejoin_writer_->write({hash_, n + 1, time_s, state()});
  }

 private:
  [[nodiscard]] std::filesystem::path file(std::int64_t n) const {
    return util::checkpoint_step_dir(util::checkpoint_root(o_.out_dir), n) / "control.ckpt";
  }
  const NodeOptions& o_;
  bool keeps_;
  std::uint64_t hash_;
  std::int64_t every_, steps_;
  std::filesystem::path rejoin_point_;
  util::ServiceCheckpoint rejoined_;
  std::unique_ptr<util::RejoinPointWriter> rejoin_writer_;
};

// The run stops at step n (bus/run_stop.hpp): its checkpoint is written, nothing of step n is sent.
int stopped(bus::Heartbeat& heartbeat, bus::Writer<msg::RotorCmd>& writer, std::int64_t n) {
  heartbeat.beat("stopped", n);
  spdlog::info("stopped at step {} as the run asked, its checkpoint written", n);
  writer.wait_for_acknowledgments(milliseconds(2000));
  return 0;
}

int run_open_loop(const scenario::Scenario& s, const NodeOptions& options) {
  bus::Participant participant({options.domain_id, options.run_id, "control_svc", !options.rejoin});
  bus::Writer<msg::RotorCmd> writer(participant);
  bus::Heartbeat heartbeat(participant);
  bus::StepCollector<msg::State> states(participant, {"dynamics_svc"}, [](const msg::State&) { return 0u; });
  bus::StopListener stop(participant);
  ControlCheckpoints checkpoints(s, options);
  if (checkpoints.resuming()) (void)checkpoints.resumed_state();  // there, whole and of this run
  const std::vector<RotorSetpoint> setpoints = open_loop_setpoints(s.aircraft, s.control);
  const bus::StepTimeouts timeouts =
      bus::step_timeouts(s.bus.startup_timeout_s, s.bus.peer_timeout_s, checkpoints.first_step());
  service::wait_for_run_readers(writer, s);
  for (std::int64_t n = checkpoints.first_step(); n <= s.time.steps; ++n) {
    heartbeat.beat("running", n);
    const msg::State state = states.wait(n, timeouts.for_step(n)).front();
    const bool stopping = stop.stops_at(n);
    checkpoints.at_step(n, state.time_s(), stopping, [] { return std::vector<double>{}; });
    if (stopping) return stopped(heartbeat, writer, n);
    writer.write(open_loop_msg(n, state.time_s(), setpoints));
    checkpoints.mark_rejoin_point(n, state.time_s(), [] { return std::vector<double>{}; });
  }
  heartbeat.beat("done", s.time.steps);
  writer.wait_for_acknowledgments(milliseconds(2000));
  return 0;
}

int run_closed_loop(const scenario::Scenario& s, const NodeOptions& options) {
  FlightController controller(s.aircraft, s.control, s.mission, s.dynamics.gravity_m_s2, s.time.dt_s);
  bus::Participant participant({options.domain_id, options.run_id, "control_svc", !options.rejoin});
  bus::Writer<msg::RotorCmd> writer(participant);
  bus::Writer<msg::Event> events(participant);
  bus::Heartbeat heartbeat(participant);
  bus::StepCollector<msg::State> states(participant, {"dynamics_svc"}, [](const msg::State&) { return 0u; });
  std::vector<std::string> ranks;
  for (int r = 0; r < s.solver.ranks; ++r) ranks.push_back("solver_rank_" + std::to_string(r));
  const auto rank_count = static_cast<std::size_t>(s.solver.ranks);
  bus::StepCollector<msg::Forces> forces(participant, ranks, [rank_count](const msg::Forces& f) {
    return f.rank() >= 0 ? static_cast<std::size_t>(f.rank()) : rank_count;
  });
  bus::StopListener stop(participant);
  ControlCheckpoints checkpoints(s, options);
  if (checkpoints.resuming()) {  // read before anything is written: a bad checkpoint changes nothing
    const std::vector<double> saved = checkpoints.resumed_state();
    util::StateReader in{saved};
    controller.restore_state(in);
    if (!options.out_dir.empty()) util::cut_step_csv(options.out_dir / "control.csv", checkpoints.first_step());
  }
  std::unique_ptr<ControlCsv> csv;
  if (!options.out_dir.empty())
    csv = std::make_unique<ControlCsv>(options.out_dir / "control.csv", checkpoints.resuming());

  // The CSV rows first: a checkpoint or rejoin point must not reach past them.
  const auto controller_state = [&] {
    if (csv) csv->flush();
    std::vector<double> values;
    util::StateWriter out{values};
    controller.save_state(out);
    return values;
  };
  const bus::StepTimeouts timeouts =
      bus::step_timeouts(s.bus.startup_timeout_s, s.bus.peer_timeout_s, checkpoints.first_step());
  service::wait_for_run_readers(writer, s);
  for (std::int64_t n = checkpoints.first_step(); n <= s.time.steps; ++n) {
    heartbeat.beat("running", n);
    const msg::State state = states.wait(n, timeouts.for_step(n)).front();
    const bool stopping = stop.stops_at(n);
    checkpoints.at_step(n, state.time_s(), stopping, controller_state);
    if (stopping) {
      events.wait_for_acknowledgments(milliseconds(2000));
      return stopped(heartbeat, writer, n);
    }
    VehicleState v = to_domain(state);
    std::optional<MeasuredLoad> load;
    if (n < s.time.steps) {  // the solver computes no forces from the final state
      load = sum_load(forces.wait(n, timeouts.for_step(n)));
      v.aero_force_inertial_n = load->force_inertial_n;
    }
    const ControlOutput out = controller.step(v);
    writer.write(closed_loop_msg(n, state.time_s(), out));
    for (const MissionEvent& e : out.events) {
      msg::Event event;
      event.step(n);
      event.time_s(state.time_s());
      event.source("control_svc");
      event.level(msg::EventLevel::INFO);
      event.kind(e.kind);
      event.text(e.text);
      events.write(event);
      spdlog::info("step {} (t = {:.6g} s): {}", n, state.time_s(), e.text);
    }
    if (csv) csv->write(v, out, load);
    checkpoints.mark_rejoin_point(n, state.time_s(), controller_state);
  }
  heartbeat.beat("done", s.time.steps);
  if (csv) {
    // The run's PNG summaries from control.csv alone (dynamics_svc may still be writing
    // trajectory.csv); a plotting failure is no failure of the flight.
    csv->close();
    try {
      for (const auto& file : plot::write_flight_plots(options.out_dir, "control.csv")) spdlog::info("wrote {}", file.string());
    } catch (const std::exception& e) {
      spdlog::warn("no plots: {}", e.what());
    }
  }
  writer.wait_for_acknowledgments(milliseconds(2000));
  events.wait_for_acknowledgments(milliseconds(2000));
  return 0;
}

}  // namespace

int run_control_node(const scenario::Scenario& s, const NodeOptions& options) {
  if (s.control.law == scenario::ControlLaw::open_loop) return run_open_loop(s, options);
  return run_closed_loop(s, options);
}

}  // namespace flightsim::control
