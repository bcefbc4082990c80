// SPDX-License-Identifier: MIT
// dynamics_svc: the 6-DOF rigid body on the bus. Runs under the launcher or by hand.
#include <exception>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "dynamics_node.hpp"
#include "scenario/load_scenario.hpp"
#include "service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace flightsim;
  return service::service_main(argc, argv, "dynamics_svc", "dynamics_svc: 6-DOF rigid body (forces in, state out)",
                            [](const scenario::Scenario& s, const util::ProcessOptions& opt, int domain) {
                              return dynamics::run_dynamics_node(s, {domain, opt.run_id, opt.out_dir, opt.scenario, opt.resume_at, opt.rejoin_points, opt.rejoin});
                            });
}
