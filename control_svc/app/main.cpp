// SPDX-License-Identifier: MIT
// control_svc: mission and control law on the bus. Runs under the launcher or by hand.
#include "control_node.hpp"
#include "service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace flightsim;
  return service::service_main(argc, argv, "control_svc", "control_svc: control law (state in, rotor_cmd out)",
                               [](const scenario::Scenario& s, const util::ProcessOptions& opt, int domain) {
                                 return control::run_control_node(s, {domain, opt.run_id, opt.out_dir, opt.scenario, opt.resume_at, opt.rejoin_points, opt.rejoin});
                               });
}
