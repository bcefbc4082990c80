// SPDX-License-Identifier: MIT
// viewer_svc: the flight as a video and a live page, headless (EGL + OpenGL ES 3), from the
// bus during a run or from a recording (--from FILE.mcap). Exit: 0 done, 1 failure, 2 bad
// input, 130 stopped by a signal (the video is closed and playable in every case).
#include <exception>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "bus/dds_security.hpp"
#include "scenario/load_scenario.hpp"
#include "util/log.hpp"
#include "util/stop_flag.hpp"
#include "viewer_svc/live/live_server.hpp"
#include "viewer_svc/node/live_source.hpp"
#include "viewer_svc/node/mcap_source.hpp"
#include "viewer_svc/node/viewer_options.hpp"

int main(int argc, char** argv) {
  using namespace flightsim;
  util::block_stop_signals();
  CLI::App app{"viewer_svc: isosurfaces, aircraft, HUD and charts into a video and a live page (headless EGL)"};
  std::filesystem::path scenario_file, out_dir, from;
  std::string run_id, log_level = "info";
  int domain_id = -1;
  app.add_option("--scenario", scenario_file, "scenario YAML file (live runs; with --from, its viewer: section)")
      ->check(CLI::ExistingFile);
  app.add_option("--run-id", run_id, "run id; the DDS partition is run/<run-id> (live runs)");
  app.add_option("--domain", domain_id, "DDS domain id (default: the scenario's bus.domain_id)");
  app.add_option("--out", out_dir, "run folder for the video and the log");
  app.add_option("--log-level", log_level, "trace, debug, info, warn or error")->capture_default_str();
  app.add_option("--from", from, "re-render a recording (MCAP) instead of listening to the bus")->check(CLI::ExistingFile);
  viewer::ViewerConfig config;
  viewer::ViewerOptionText text;
  viewer::EglPlatform platform = viewer::EglPlatform::automatic;
  viewer::add_viewer_options(app, config, text);
  try {
    app.parse(argc, argv);
    viewer::finish_viewer_options(text, config, platform);
    if (from.empty() && (scenario_file.empty() || run_id.empty())) {
      throw CLI::ValidationError("--scenario/--run-id", "a live run needs both (or give --from FILE.mcap)");
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::filesystem::path log_file;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir / "logs");
    log_file = out_dir / "logs" / "viewer_svc.log";
  }
  std::optional<scenario::Scenario> s;
  if (!scenario_file.empty()) {
    s = scenario::load_scenario_or_exit(scenario_file);  // exit 2 before any DDS or EGL work
    viewer::apply_scenario_viewer(s->viewer, app, config);  // flags given win
    bus::use_security(s->bus.security);  // before any participant exists
  }
  util::init_logging("viewer_svc", log_level, log_file);
  try {
    std::filesystem::path video;
    if (config.video && (!from.empty() || s->output.video)) {  // a re-render always makes its video
      video = config.video_file;
      if (video.is_relative() && !out_dir.empty()) video = out_dir / video;
    }
    viewer::ViewerPipeline pipeline(config, from.empty(), video, platform);
    std::unique_ptr<viewer::LiveServer> live;
    if (config.live_port > 0) {
      live = std::make_unique<viewer::LiveServer>(config.live_bind, config.live_port);
      pipeline.attach_live_server(live.get());
      spdlog::info("viewer: live page at http://{}:{}/", config.live_bind, live->port());
    }
    if (!from.empty()) {
      const auto summary = viewer::replay_recording(from, pipeline);
      spdlog::info("viewer: {} re-rendered: {} messages, {} frames, {:.0f} ms per frame", from.string(), summary.messages_used,
                   pipeline.stats().frames_rendered, pipeline.stats().mean_frame_ms);
      return util::stop_requested() ? 130 : 0;
    }
    return viewer::run_live(pipeline, {domain_id >= 0 ? domain_id : s->bus.domain_id, run_id, s->bus.startup_timeout_s,
                                       s->bus.peer_timeout_s});
  } catch (const std::exception& e) {
    spdlog::error("viewer: {}", e.what());
    return 1;
  }
}
