// SPDX-License-Identifier: MIT
#include "bus/multi_host_profile.hpp"

#include "bus/dds_profile_text.hpp"

namespace flightsim::bus {
namespace {

// The text from the line holding `open` through the line holding `close`, found after `from`.
struct Block {
  std::size_t begin, end;
};
Block find_block(const std::string& text, const std::string& open, const std::string& close, std::size_t from = 0) {
  const std::size_t at = text.find(open, from);
  const std::size_t stop = at == std::string::npos ? at : text.find(close, at);
  if (stop == std::string::npos)
    throw std::logic_error("the embedded DDS profile has no " + open + " ... " + close + " (multi_host_profile.cpp)");
  const std::size_t begin = text.rfind('\n', at) + 1;
  const std::size_t end = text.find('\n', stop) + 1;
  return {begin, end};
}

void replace(std::string& text, const Block& b, const std::string& with) { text.replace(b.begin, b.end - b.begin, with); }

std::string locators(const std::vector<std::string>& addresses, const std::string& indent) {
  std::string out;
  for (const std::string& a : addresses)
    out += indent + "<locator>\n" + indent + "  <udpv4>\n" + indent + "    <address>" + a + "</address>\n" + indent +
           "  </udpv4>\n" + indent + "</locator>\n";
  return out;
}

}  // namespace

std::string multi_host_profile(const std::vector<std::string>& addresses, const std::string& discovery_server) {
  std::string xml = dds_profile_xml;
  const std::string comment_end = "-->";
  xml.replace(xml.find("<!--"), xml.find(comment_end) + comment_end.size() - xml.find("<!--"),
              "<!-- Written by flightsim run --hosts: the embedded profile (common/bus/flightsim_dds_profile.xml)\n"
              "     over UDP on the run's hosts, without shared memory. -->");
  // Unicast locators: by default every whitelisted interface of the process's own host.
  replace(xml, find_block(xml, "<metatrafficUnicastLocatorList>", "</metatrafficUnicastLocatorList>"), "");
  const Block peers = find_block(xml, "<initialPeersList>", "</initialPeersList>");
  if (discovery_server.empty()) {
    replace(xml, peers, "          <initialPeersList>\n" + locators(addresses, "            ") + "          </initialPeersList>\n");
  } else {  // a client of the server: it alone knows every participant
    replace(xml, peers, "");
    const Block config = find_block(xml, "<discovery_config>", "<discovery_config>");
    std::string server = locators({discovery_server}, "                  ");
    server.replace(server.find("</address>") + 10, 0, "\n                      <port>" + std::to_string(discovery_server_port) + "</port>");
    replace(xml, config,
            "          <discovery_config>\n            <discoveryProtocol>CLIENT</discoveryProtocol>\n"
            "            <discoveryServersList>\n              <RemoteServer prefix=\"" + std::string(discovery_server_prefix) +
                "\">\n                <metatrafficUnicastLocatorList>\n" + server +
                "                </metatrafficUnicastLocatorList>\n              </RemoteServer>\n"
                "            </discoveryServersList>\n");
  }
  const Block white = find_block(xml, "<interfaceWhiteList>", "</interfaceWhiteList>");
  std::string list = "        <interfaceWhiteList>\n";
  for (const std::string& a : addresses) list += "          <address>" + a + "</address>\n";
  // Clients of a server on one host reach each other by loopback (Fast DDS 2.9 picks it for
  // participants it takes to be local; without it, measured: they never match).
  if (!discovery_server.empty()) list += "          <address>127.0.0.1</address>\n";
  replace(xml, white, list + "        </interfaceWhiteList>\n");
  const Block shm_use = find_block(xml, "<transport_id>flightsim_shm</transport_id>", "</transport_id>",
                                   xml.find("<userTransports>"));
  replace(xml, shm_use, "");
  const Block shm = find_block(xml, "<transport_descriptor>", "</transport_descriptor>");
  if (xml.substr(shm.begin, shm.end - shm.begin).find("flightsim_shm") == std::string::npos)
    throw std::logic_error("the embedded DDS profile's first transport is not flightsim_shm (multi_host_profile.cpp)");
  replace(xml, shm, "");
  return xml;
}

}  // namespace flightsim::bus
