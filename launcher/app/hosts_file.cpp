// SPDX-License-Identifier: MIT
#include "hosts_file.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include <yaml-cpp/yaml.h>

#include "shell_command.hpp"

namespace flightsim::launcher {
namespace {

bool ipv4(const std::string& text) {
  static const std::regex octets(R"((\d{1,3})\.(\d{1,3})\.(\d{1,3})\.(\d{1,3}))");
  std::smatch m;
  if (!std::regex_match(text, m, octets)) return false;
  for (int i = 1; i <= 4; ++i)
    if (std::stoi(m[i].str()) > 255) return false;
  return true;
}

class Issues {
 public:
  explicit Issues(std::filesystem::path file) : file_(std::move(file)) {}
  void add(const YAML::Node& at, const std::string& key, const std::string& expected, const std::string& found) {
    const YAML::Mark m = at.Mark();
    text_.append(file_.string());
    if (m.line >= 0) text_.append(":").append(std::to_string(m.line + 1)).append(":").append(std::to_string(m.column + 1));
    text_.append(": ").append(key).append(": expected ").append(expected).append(", found ").append(found).append("\n");
  }
  void throw_if_any() const {
    if (!text_.empty()) throw HostsFileError(text_.substr(0, text_.size() - 1));
  }

 private:
  std::filesystem::path file_;
  std::string text_;
};

std::string found(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return n.IsSequence() ? "a list" : "a mapping";
}

std::string text_of(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : std::string{}; }

}  // namespace

const Host& HostsPlan::host(const std::string& name) const {
  for (const Host& h : hosts)
    if (h.name == name) return h;
  throw std::logic_error("no host " + name);
}

std::vector<std::string> HostsPlan::addresses() const {
  std::vector<std::string> out;
  for (const Host& h : hosts) out.push_back(h.address);
  return out;
}

std::vector<Host> HostsPlan::remote_hosts_in_use() const {
  std::vector<Host> out;
  for (const Host& h : hosts) {
    if (is_local(h.name)) continue;
    const bool serves = std::any_of(service_host.begin(), service_host.end(), [&](const auto& kv) { return kv.second == h.name; });
    if (h.ranks > 0 || serves) out.push_back(h);
  }
  return out;
}

std::string HostsPlan::agent_command(const Host& h, const std::string& command) const {
  return shell_quoted(agent) + " " + shell_quoted(h.address) + " " + shell_quoted(command);
}

HostsPlan read_hosts_file(const std::filesystem::path& file, int solver_ranks) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw HostsFileError(file.string() + ": expected a readable hosts file, found none");
  } catch (const YAML::Exception& e) {
    throw HostsFileError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                         ": not YAML: " + e.msg);
  }
  Issues issues(file);
  HostsPlan plan;
  plan.file = file;
  if (!root.IsMap()) {
    issues.add(root, "the file", "a mapping with launcher, network and hosts", found(root));
    issues.throw_if_any();
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key != "launcher" && key != "network" && key != "agent" && key != "discovery" && key != "file_system" &&
        key != "hosts")
      issues.add(kv.first, key, "one of launcher, network, agent, discovery, file_system, hosts", "an unknown key");
  }
  const YAML::Node network = root["network"];
  static const std::regex cidr(R"((\d{1,3}(\.\d{1,3}){3})/(\d{1,2}))");
  std::smatch m;
  plan.network = text_of(network);
  if (!std::regex_match(plan.network, m, cidr) || !ipv4(m[1].str()) || std::stoi(m[3].str()) > 32)
    issues.add(network, "network", "the hosts' network as an IPv4 CIDR, e.g. 198.51.100.0/24", found(network));
  if (const YAML::Node agent = root["agent"]; agent.IsDefined()) {
    plan.agent = text_of(agent);
    if (plan.agent.empty()) issues.add(agent, "agent", "a program mpirun starts its daemons with (e.g. ssh)", found(agent));
  }
  const YAML::Node hosts = root["hosts"];
  std::set<std::string> names, addresses;
  int ranks = 0;
  if (!hosts.IsSequence() || hosts.size() == 0) {
    issues.add(hosts, "hosts", "a list of hosts ({name, address, ranks, services})", found(hosts));
  } else {
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      const YAML::Node h = hosts[i];
      const std::string at = "hosts[" + std::to_string(i) + "]";
      if (!h.IsMap()) {
        issues.add(h, at, "a mapping {name, address, ranks, services}", found(h));
        continue;
      }
      for (const auto& kv : h) {
        const std::string key = kv.first.Scalar();
        if (key != "name" && key != "address" && key != "ranks" && key != "services")
          issues.add(kv.first, at + "." + key, "one of name, address, ranks, services", "an unknown key");
      }
      Host host;
      host.name = text_of(h["name"]);
      if (!std::regex_match(host.name, std::regex("[A-Za-z0-9._-]+")))
        issues.add(h["name"], at + ".name", "a name of letters, digits, '.', '_' or '-'", found(h["name"]));
      else if (!names.insert(host.name).second)
        issues.add(h["name"], at + ".name", "a name no other host has", "'" + host.name + "' again");
      host.address = text_of(h["address"]);
      if (!ipv4(host.address))
        issues.add(h["address"], at + ".address", "the host's IPv4 address on the network", found(h["address"]));
      else if (!addresses.insert(host.address).second)
        issues.add(h["address"], at + ".address", "an address no other host has", "'" + host.address + "' again");
      if (const YAML::Node r = h["ranks"]; r.IsDefined()) {
        try {
          host.ranks = r.as<int>();
          if (host.ranks < 0) throw YAML::Exception(r.Mark(), "negative");
        } catch (const YAML::Exception&) {
          issues.add(r, at + ".ranks", "a number of solver ranks (0 or more)", found(r));
          host.ranks = 0;
        }
      }
      ranks += host.ranks;
      if (const YAML::Node services = h["services"]; services.IsDefined()) {
        if (!services.IsSequence()) {
          issues.add(services, at + ".services", "a list of dynamics_svc, control_svc, recorder, viewer_svc", found(services));
        } else {
          for (std::size_t k = 0; k < services.size(); ++k) {
            const std::string name = text_of(services[k]);
            const std::string where = at + ".services[" + std::to_string(k) + "]";
            if (std::find(placeable_services.begin(), placeable_services.end(), name) == placeable_services.end())
              issues.add(services[k], where, "one of dynamics_svc, control_svc, recorder, viewer_svc", found(services[k]));
            else if (plan.service_host.contains(name))
              issues.add(services[k], where, name + " on one host only", "it on " + plan.service_host[name] + " already");
            else
              plan.service_host[name] = host.name;
          }
        }
      }
      plan.hosts.push_back(host);
    }
    if (ranks != solver_ranks)
      issues.add(hosts, "hosts[].ranks", "as many solver ranks as the scenario's solver.ranks (" +
                                             std::to_string(solver_ranks) + ")",
                 std::to_string(ranks));
  }
  // Every host a peer of every other is fine for a few; a server scales to many.
  plan.discovery_server = plan.hosts.size() > 8;
  if (const YAML::Node d = root["discovery"]; d.IsDefined()) {
    plan.discovery_given = true;
    if (text_of(d) == "server" || text_of(d) == "unicast") plan.discovery_server = text_of(d) == "server";
    else issues.add(d, "discovery", "unicast or server", found(d));
  }
  if (const YAML::Node fsys = root["file_system"]; fsys.IsDefined()) {
    if (text_of(fsys) == "shared" || text_of(fsys) == "separate") plan.shared_file_system = text_of(fsys) == "shared";
    else issues.add(fsys, "file_system", "shared (every host sees the run folder) or separate", found(fsys));
  }
  const YAML::Node launcher = root["launcher"];
  plan.launcher_host = text_of(launcher);
  if (!names.contains(plan.launcher_host))
    issues.add(launcher, "launcher", "the name of the host this launcher runs on, one of the hosts", found(launcher));
  issues.throw_if_any();
  for (const std::string& service : placeable_services)
    if (!plan.service_host.contains(service)) plan.service_host[service] = plan.launcher_host;
  return plan;
}

}  // namespace flightsim::launcher
