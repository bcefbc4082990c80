// SPDX-License-Identifier: MIT
// The hosts file of a run over several hosts (issue 21) and the DDS profile written for it: a
// good file places every rank and service; a bad one is refused naming the file, the place,
// what was expected and what was found.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "bus/multi_host_profile.hpp"
#include "hosts_file.hpp"

namespace flightsim::launcher {
namespace {
namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("flightsim-hosts-" + std::to_string(getpid()) + "-" + name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

const std::string good = "launcher: a\nnetwork: 198.51.100.0/24\nhosts:\n"
                         "  - {name: a, address: 198.51.100.1, ranks: 1, services: [recorder]}\n"
                         "  - {name: b, address: 198.51.100.2, ranks: 2}\n"
                         "  - {name: c, address: 198.51.100.3, services: [dynamics_svc, control_svc]}\n";

std::string error_of(const std::string& text, int ranks = 3) {
  const fs::path file = write("bad", text);
  try {
    (void)read_hosts_file(file, ranks);
  } catch (const HostsFileError& e) {
    return e.what();
  }
  return {};
}

TEST(HostsFile, PlacesEveryRankAndServiceTheUnplacedOnTheLaunchersHost) {
  const HostsPlan plan = read_hosts_file(write("good", good), 3);
  EXPECT_EQ(plan.launcher_host, "a");
  EXPECT_EQ(plan.agent, "ssh");
  ASSERT_EQ(plan.hosts.size(), 3u);
  EXPECT_EQ(plan.hosts[1].ranks, 2);
  EXPECT_EQ(plan.service_host.at("dynamics_svc"), "c");
  EXPECT_EQ(plan.service_host.at("recorder"), "a");
  EXPECT_EQ(plan.service_host.at("viewer_svc"), "a");  // not placed: with the launcher
  EXPECT_EQ(plan.addresses(), (std::vector<std::string>{"198.51.100.1", "198.51.100.2", "198.51.100.3"}));
  EXPECT_FALSE(plan.discovery_server);  // three hosts: each a peer of the others
  EXPECT_TRUE(read_hosts_file(write("server", good + "discovery: server\n"), 3).discovery_server);
  EXPECT_TRUE(plan.shared_file_system);  // unless the file says separate
  EXPECT_FALSE(read_hosts_file(write("separate", good + "file_system: separate\n"), 3).shared_file_system);
  std::vector<std::string> remote;
  for (const Host& h : plan.remote_hosts_in_use()) remote.push_back(h.name);
  EXPECT_EQ(remote, (std::vector<std::string>{"b", "c"}));
}

TEST(HostsFile, ABadFileIsRefusedNamingThePlaceWhatWasExpectedAndFound) {
  EXPECT_NE(error_of(good, 4).find("hosts[].ranks: expected as many solver ranks as the scenario's solver.ranks (4), found 3"),
            std::string::npos);
  std::string text = good;
  text.replace(text.find("198.51.100.2"), 12, "198.51.100.300");
  std::string e = error_of(text);
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("hosts[1].address: expected the host's IPv4 address on the network, found '198.51.100.300'"), std::string::npos) << e;
  text = good;
  text.replace(text.find("control_svc"), 11, "contrl_svc");
  e = error_of(text);
  EXPECT_NE(e.find("hosts[2].services[1]: expected one of dynamics_svc, control_svc, recorder, viewer_svc, found 'contrl_svc'"),
            std::string::npos) << e;
  e = error_of("launcher: z\nnetwork: 10.0.0.0\nhosts:\n  - {name: a, address: 10.0.0.1, ranks: 3, colour: red}\n");
  EXPECT_NE(e.find("network: expected the hosts' network as an IPv4 CIDR"), std::string::npos) << e;
  EXPECT_NE(e.find("launcher: expected the name of the host this launcher runs on, one of the hosts, found 'z'"), std::string::npos) << e;
  EXPECT_NE(e.find("hosts[0].colour: expected one of name, address, ranks, services"), std::string::npos) << e;
  e = error_of(good + "  - {name: a, address: 198.51.100.1, services: [recorder]}\n");
  EXPECT_NE(e.find("hosts[3].name: expected a name no other host has, found 'a' again"), std::string::npos) << e;
  EXPECT_NE(e.find("hosts[3].address: expected an address no other host has"), std::string::npos) << e;
  EXPECT_NE(e.find("hosts[3].services[0]: expected recorder on one host only"), std::string::npos) << e;
  EXPECT_NE(error_of(good + "discovery: gossip\n").find("discovery: expected unicast or server, found 'gossip'"),
            std::string::npos);
  EXPECT_NE(error_of(good + "file_system: nfs\n").find("file_system: expected shared (every host sees the run folder) or separate, found 'nfs'"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("expected a mapping with launcher, network and hosts, found a list"), std::string::npos);
  EXPECT_NE(error_of("a: [").find("not YAML"), std::string::npos);
}

TEST(MultiHostProfile, UdpOnTheHostsAddressesEveryHostAPeerNoSharedMemory) {
  const std::string xml = bus::multi_host_profile({"198.51.100.1", "198.51.100.2"});
  EXPECT_EQ(xml.find("127.0.0.1"), std::string::npos);
  EXPECT_EQ(xml.find("SHM"), std::string::npos);
  EXPECT_EQ(xml.find("flightsim_shm"), std::string::npos);
  EXPECT_EQ(xml.find("metatrafficUnicastLocatorList"), std::string::npos);
  EXPECT_NE(xml.find("<participant profile_name=\"flightsim_participant\">"), std::string::npos);
  for (const char* a : {"198.51.100.1", "198.51.100.2"}) {
    std::size_t n = 0;
    for (std::size_t at = xml.find(a); at != std::string::npos; at = xml.find(a, at + 1)) ++n;
    EXPECT_EQ(n, 2u) << a << " (once in the interface list, once a peer)";
  }
  EXPECT_NE(xml.find("<leaseDuration><sec>4</sec></leaseDuration>"), std::string::npos);  // the rest kept
  const std::string client = bus::multi_host_profile({"198.51.100.1", "198.51.100.2"}, "198.51.100.1");
  EXPECT_NE(client.find("<discoveryProtocol>CLIENT</discoveryProtocol>"), std::string::npos);
  EXPECT_NE(client.find("<RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\">"), std::string::npos);
  EXPECT_NE(client.find("<port>11811</port>"), std::string::npos);
  EXPECT_EQ(client.find("initialPeersList"), std::string::npos);
}

}  // namespace
}  // namespace flightsim::launcher
