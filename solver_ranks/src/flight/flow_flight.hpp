// SPDX-License-Identifier: MIT
#pragma once
// The flight model of the Euler solver: the flow on this rank's cells, moved with the body from
// state to state, its rotors acting through a rotor model (flight/rotor_model.hpp). Per step:
// the loads of q^n as named parts, the field lattices (the viewer's) on their cadence, VTU and
// checkpoints on theirs (the flow and the rotor model's state: resume() goes on from one bit for
// bit), a row of rotor_loads.csv and of airframe_loads.csv (rank 0); at the end, where a step's time
// went (solver_timing.json). No DDS: the field slices go to a sink the caller gives.
#include "flight/airframe_loads_csv.hpp"
#include "flight/flight_model.hpp"
#include "flight/rotor_loads_csv.hpp"
#include "flight/rotor_model.hpp"
#include "numerics/eos.hpp"
#include "run/flow_run.hpp"
#include "sampling/lattice_sampler.hpp"

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flightsim::solver {

// A sampled lattice of step `step`: "volume" or "plane_<k>", one of `count` sent per step.
using FieldSink = std::function<void(std::int64_t step, double time_s, const LatticeSampler& sampler,
                                     const std::string& lattice, int count)>;

struct FieldLattices {
  LatticeGeometry volume;                // body axes, solver units
  std::vector<LatticeGeometry> planes{};
  int every = 1;                         // steps
  FieldSink sink{};
};

struct FlowFlightSetup {
  ReferenceScales scales{};
  double dt = 0.0;                                         // a flight step, solver units
  std::function<Primitive(double, double, double)> initial_flow{};  // at body-frame points, solver units
  std::function<std::unique_ptr<RotorModel>(FlowRun&, const RigidPose& body)> make_rotors{};
  std::vector<std::string> rotor_names{};                  // the aircraft's, in order
  int output_every = 0;                                    // VTU every K steps (0: none)
  std::int64_t output_also_at = -1;                        // and at this step (a captive run's last)
  std::filesystem::path checkpoint_dir{};                  // step_<n>/rank_<r>.ckpt, the last two kept; empty: none
  std::filesystem::path rotor_loads_csv{};                 // rank 0; empty: none
  std::filesystem::path airframe_loads_csv{};              // rank 0; empty: none
  std::filesystem::path timing_json{};                     // rank 0; empty: none
  std::optional<FieldLattices> fields{};
};

class FlowFlight final : public FlightModel {
 public:
  FlowFlight(FlowRun& run, FlowFlightSetup setup);

  void start(const BodyState& first) override;
  void resume(const BodyState& at) override;
  [[nodiscard]] std::vector<PartLoad> loads(const BodyState& now) override;
  void observe(const BodyState& now) override;
  void command(const BodyState& now, std::span<const RotorCommand> commands) override;
  [[nodiscard]] StepReport advance(const BodyState& now, const BodyState& next, const StepProgress& progress) override;
  void stepped(const BodyState& now) override;
  void checkpoint(const BodyState& now) override;
  void finish(double bus_wait_s_per_step) override;

  // Each rotor's whole load (summed over the ranks) from the last loads(), solver units.
  [[nodiscard]] const std::vector<RotorLoad>& whole_rotor_loads() const noexcept { return whole_; }
  [[nodiscard]] const RotorModel& rotors() const { return *rotors_; }
  // The last advance's inner iterations and residuals.
  [[nodiscard]] const StepReport& last_step() const noexcept { return last_step_; }

 private:
  // Where a rank's step time goes (DESIGN §6: the flight benchmark reports the split).
  struct Timing {
    double solver_s = 0.0, sources_s = 0.0, imbalance_s = 0.0, field_s = 0.0, checkpoint_s = 0.0;
    long steps = 0, inner_iterations = 0, checkpoints = 0;
  };

  void make_rotor_model(const RigidPose& pose);
  // rotor_loads.csv and airframe_loads.csv (rank 0), the rotor angle buffers and the field lattices.
  void open_outputs(RotorLoadsCsv::Mode csv_mode);
  [[nodiscard]] bool writes_rotor_loads() const;
  // Every rank: the airframe's patches summed (collective); rank 0 writes the row.
  void write_airframe_loads(const BodyState& now, std::span<const PatchForce> walls);

  FlowRun& run_;
  FlowFlightSetup setup_;
  int rank_ = 0;
  double t_ = 0.0;  // solver time of the current state
  bool first_command_ = true;
  std::unique_ptr<RotorModel> rotors_;
  std::optional<RotorLoadsCsv> csv_;
  std::vector<std::size_t> airframe_patches_;  // wall patches that are not a rotor's; empty: no airframe_loads.csv
  std::optional<AirframeLoadsCsv> airframe_csv_;
  std::vector<double> angles_, tilts_;
  std::vector<RotorLoad> whole_;
  std::optional<LatticeSampler> sampler_;
  std::deque<LatticeSampler> plane_samplers_;
  Timing timing_;
  StepReport last_step_;
};

}  // namespace flightsim::solver
