// SPDX-License-Identifier: MIT
// recorder: archives every topic of a run to MCAP, and reads recordings back (DESIGN §1).
//   record, info, recover, play, export, the Foxglove bridge (bridge: a live run; serve: a
//   recording), and the benchmark with its load generator.
// Exit status: 0 done, 1 a failure (damaged file, bus), 2 bad command line, 130 stopped.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "bridge_command.hpp"
#include "bus/step_collector.hpp"
#include "bus_player.hpp"
#include "csv_export.hpp"
#include "load_generator.hpp"
#include "mcap/mcap_info.hpp"
#include "mcap/mcap_recover.hpp"
#include "record_command.hpp"
#include "recorder_bench.hpp"
#include "util/log.hpp"
#include "util/stop_flag.hpp"

namespace {
namespace fs = std::filesystem;
using namespace flightsim;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string self_exe(const char* argv0) {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

}  // namespace

int main(int argc, char** argv) {
  util::block_stop_signals();  // before DDS starts threads
  CLI::App app{"recorder: every topic of a flightsim run to MCAP (https://mcap.dev), and back"};
  app.require_subcommand(1);
  std::string log_level = "info";
  fs::path log_file;
  app.add_option("--log-level", log_level, "trace, debug, info, warn or error");
  app.add_option("--log-file", log_file, "also log to this file");

  recorder::RecordOptions rec;
  double duration_s = 0.0;
  fs::path scenario;
  std::string compression = "zstd";
  auto* record = app.add_subcommand("record", "record every topic of a partition until Ctrl-C / SIGTERM");
  record->add_option("--out", rec.out, "MCAP file to write")->required();
  record->add_option("--domain", rec.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  record->add_option("--partition", rec.partition, "DDS partition, e.g. run/<run-id> (default: the default partition)");
  record->add_option("--topics", rec.topics, "regex on topic names (default: all)");
  record->add_option("--duration", duration_s, "stop after this many seconds (default: on a signal)");
  record->add_option("--scenario", scenario, "scenario file to store in the recording (provenance)")
      ->check(CLI::ExistingFile);
  record->add_option("--compression", compression, "chunk compression")->check(CLI::IsMember({"zstd", "none"}));
  fs::path carry_from;
  long long carry_before = -1;
  auto* carry = record->add_option("--carry-from", carry_from,
                                   "a resumed run: start with this recording's messages before --carry-before-step")
                    ->check(CLI::ExistingFile);
  record->add_option("--carry-before-step", carry_before, "the step the run resumes at")
      ->check(CLI::NonNegativeNumber)
      ->needs(carry);
  carry->needs(record->get_option("--carry-before-step"));
  record->add_option("--checkpoint-every-steps", rec.checkpoint_every_steps,
                     "the run's checkpoint interval: the recording reaches the disk a step after each checkpoint")
      ->check(CLI::NonNegativeNumber);

  fs::path file;
  auto* info = app.add_subcommand("info", "topics, types, counts, rates, duration, size, damage");
  info->add_option("file", file, "MCAP file")->required();

  fs::path recovered;
  auto* recover = app.add_subcommand("recover", "rewrite a recording cut short into a complete, indexed file");
  recover->add_option("file", file, "MCAP file")->required();
  recover->add_option("--out", recovered, "write here instead of replacing FILE");

  recorder::PlayOptions play;
  std::string play_partition;
  auto* play_cmd = app.add_subcommand("play", "republish a recording's raw CDR on the bus");
  play_cmd->add_option("file", play.file, "MCAP file")->required()->check(CLI::ExistingFile);
  auto* rate = play_cmd->add_option("--rate", play.rate, "speed factor on the recorded timing")->check(CLI::PositiveNumber);
  play_cmd->add_flag("--fast", play.fast, "as fast as the readers take it")->excludes(rate);
  play_cmd->add_option("--topics", play.topics, "regex on topic names (default: all)");
  play_cmd->add_option("--start", play.start_s, "seconds from the start of the recording");
  play_cmd->add_option("--end", play.end_s, "seconds from the start of the recording");
  play_cmd->add_option("--partition", play_partition, "DDS partition (default: each channel's recorded one)");
  play_cmd->add_option("--domain", play.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  play_cmd->add_option("--wait-readers", play.wait_readers, "wait until every writer has this many readers");
  play_cmd->add_option("--wait", play.wait_s, "... for at most this many seconds");

  std::string topic;
  bool csv = false;
  auto* export_cmd = app.add_subcommand("export", "a topic as a time series (CSV on stdout)");
  export_cmd->add_option("file", file, "MCAP file")->required();
  export_cmd->add_option("--topic", topic, "topic, e.g. state or rt/flightsim/state")->required();
  export_cmd->add_flag("--csv", csv, "CSV (the only format so far)")->required();

  // The Foxglove WebSocket bridge (issue 24).
  recorder::BridgeCommandOptions bridge;
  double max_queue_mb = 64.0;
  auto add_ws_options = [&](CLI::App* cmd) {
    cmd->add_option("--port", bridge.ws.port, "TCP port of the WebSocket server (0: any free one)")->check(CLI::Range(0, 65535));
    cmd->add_option("--bind", bridge.ws.bind_address, "address to listen on (0.0.0.0: every interface)");
    cmd->add_option("--max-queue-mb", max_queue_mb, "a client further behind than this is dropped")->check(CLI::PositiveNumber);
  };
  auto* bridge_cmd = app.add_subcommand("bridge", "serve a live run to Foxglove (WebSocket, foxglove.websocket.v1) until Ctrl-C / SIGTERM");
  bridge_cmd->add_option("--domain", bridge.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  bridge_cmd->add_option("--partition", bridge.partition, "DDS partition, e.g. run/<run-id>");
  bridge_cmd->add_option("--topics", bridge.topics, "regex on topic names (default: all)");
  std::vector<std::string> bridge_info;
  bridge_cmd->add_option("--info", bridge_info, "KEY=VALUE for the server's metadata (the launcher's dt_s, steps)");
  add_ws_options(bridge_cmd);
  foxglove::PlaybackOptions playback;
  auto* serve_cmd = app.add_subcommand("serve", "serve a recording to Foxglove, with play, pause, speed and seek");
  serve_cmd->add_option("file", file, "MCAP file")->required()->check(CLI::ExistingFile);
  serve_cmd->add_option("--speed", playback.speed, "factor on simulated time")->check(CLI::PositiveNumber);
  serve_cmd->add_flag("--paused", playback.paused, "start paused (playback.paused = false plays)");
  add_ws_options(serve_cmd);

  recorder::LoadOptions load;
  fs::path load_report;
  auto* loadgen = app.add_subcommand("loadgen", "publish a run's heaviest load (for the bench and the no-loss test)");
  loadgen->add_option("--run-id", load.run_id, "partition run/<run-id>")->required();
  loadgen->add_option("--domain", load.domain_id, "DDS domain id");
  loadgen->add_option("--ranks", load.ranks, "solver ranks to imitate");
  loadgen->add_option("--steps", load.steps, "steps");
  loadgen->add_option("--slice-every", load.slice_every, "a field slice every this many steps");
  loadgen->add_option("--slice-mb", load.slice_mb, "MB per field slice and rank");
  loadgen->add_flag("--slice-keep-all", load.slice_keep_all, "field_slice writer keep-all bounded instead of the project QoS");
  loadgen->add_option("--mb-per-s", load.mb_per_s, "pace to this payload rate (default: unpaced)");
  loadgen->add_option("--wait-readers", load.wait_readers, "readers each writer waits for before the first sample");
  loadgen->add_option("--report", load_report, "write 'topic count' lines here");

  recorder::BenchConfig bench;
  auto* bench_cmd = app.add_subcommand("bench", "flightsim bench recorder: write rate without loss (JSON last line)");
  bench_cmd->add_flag("--quick", bench.quick, "a smaller version for CI");
  bench_cmd->add_option("--domain", bench.domain_id, "DDS domain id");

  CLI11_PARSE(app, argc, argv);
  util::init_logging("recorder", log_level, log_file);
  try {
    if (record->parsed()) {
      if (!scenario.empty()) rec.provenance["scenario"] = read_text(scenario);
      if (rec.partition.rfind("run/", 0) == 0) rec.provenance["run_id"] = rec.partition.substr(4);
      rec.mcap.compression = compression == "none" ? mcap::Compression::none : mcap::Compression::zstd;
      if (!carry_from.empty()) rec.carry = recorder::CarryOver{carry_from, carry_before};
      return recorder::record_command(rec, duration_s);
    }
    bridge.ws.max_queued_bytes = static_cast<std::size_t>(max_queue_mb * 1e6);
    for (const std::string& kv : bridge_info) {
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) {
        spdlog::error("--info: expected KEY=VALUE, found '{}'", kv);
        return 2;
      }
      bridge.info[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    if (bridge_cmd->parsed()) return recorder::bridge_command(bridge);
    if (serve_cmd->parsed()) return recorder::serve_command(file, bridge.ws, playback);
    if (info->parsed()) {
      std::cout << mcap::render_info(mcap::info(file));
      return 0;
    }
    if (recover->parsed()) {
      const fs::path out = recovered.empty() ? fs::path(file.string() + ".recovering") : recovered;
      const mcap::RecoverReport r = mcap::recover(file, out);
      if (recovered.empty()) fs::rename(out, file);
      std::printf("%s: %llu messages in %s (read %llu of %llu bytes)%s%s\n", file.c_str(),
                  static_cast<unsigned long long>(r.messages), (recovered.empty() ? file : recovered).c_str(),
                  static_cast<unsigned long long>(r.readable_bytes), static_cast<unsigned long long>(r.input_size),
                  r.damage.empty() ? "" : "; stopped at: ", r.damage.c_str());
      return 0;
    }
    if (play_cmd->parsed()) {
      if (!play_partition.empty()) play.partition = play_partition;
      const recorder::PlayReport r = recorder::play(play);
      spdlog::info("played {} messages ({:.3f} MB) in {:.3f} s", r.messages, r.bytes / 1e6, r.wall_s);
      for (const auto& [t, n] : r.per_topic) spdlog::info("  {}: {}", t, n);
      return 0;
    }
    if (export_cmd->parsed()) {
      recorder::export_csv(file, topic, std::cout);
      return 0;
    }
    if (loadgen->parsed()) {
      const recorder::LoadReport r = recorder::generate_load(load);
      std::ofstream out(load_report.empty() ? fs::path("/dev/stdout") : load_report);
      for (const auto& [t, n] : r.published) out << t << ' ' << n << '\n';
      spdlog::info("published {:.3f} MB in {:.3f} s", r.bytes / 1e6, r.wall_s);
      return 0;
    }
    bench.load_generator = self_exe(argv[0]);
    return recorder::run_recorder_bench(bench);
  } catch (const bus::StopRequested&) {
    spdlog::warn("stopped by signal {}", util::stop_signal());
    return 130;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
