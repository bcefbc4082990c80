// SPDX-License-Identifier: MIT
#include "viewer_svc/node/viewer_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "viewer_svc/live/live_server.hpp"
#include "viewer_svc/node/msg_convert.hpp"
#include "viewer_svc/render/overlay.hpp"
#include "viewer_svc/render/scene_renderer.hpp"
#include "viewer_svc/render/video_output.hpp"

namespace flightsim::viewer {

ViewerPipeline::ViewerPipeline(const ViewerConfig& config, bool live, const std::filesystem::path& video_file, EglPlatform platform)
    : config_(config), live_mode_(live), context_(platform), builder_(config), history_(std::max(60.0, 2.0 * config.chart_window_s)) {
  renderer_ = std::make_unique<SceneRenderer>(config.width, config.height, config.msaa_samples);
  if (!video_file.empty()) {
    video_ = std::make_unique<VideoOutput>(VideoSettings{video_file, config.codec, config.fps, config.width, config.height});
  }
  spdlog::info("viewer: EGL {} ({}), {}x{}, video {}", context_.platform_name(), context_.description(), config.width,
               config.height, video_file.empty() ? std::string("off") : video_file.string());
}

ViewerPipeline::~ViewerPipeline() = default;

const std::string& ViewerPipeline::renderer_description() const noexcept { return context_.description(); }

void ViewerPipeline::on_run_info(const msg::RunInfo& info) {
  run_info_ = info;
  rotors_ = rotors_from_msg(info);
  // A run with rotors sends rotor_cmd every step: frames wait for it from the start, not only
  // once the first one happens to have arrived (live, it may come after the first field).
  rotor_stream_ = rotor_stream_ || !rotors_.empty();
  release_waiting();
}

void ViewerPipeline::on_surface_mesh(const msg::SurfaceMesh& mesh) {
  surface_ = from_msg(mesh);
  release_waiting();
}

bool ViewerPipeline::inputs_complete() const noexcept {
  return inputs_over_ || (run_info_ && (run_info_->surface_triangles() == 0 || surface_));
}

void ViewerPipeline::release_waiting() {
  if (!inputs_complete()) return;
  auto waiting = std::move(waiting_);
  waiting_.clear();
  for (const auto& sample : waiting) {
    std::visit([this](const auto& m) {
      using M = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<M, msg::State>) on_state(m);
      else if constexpr (std::is_same_v<M, msg::RotorCmd>) on_rotor_cmd(m);
      else on_field_slice(m);
    }, sample);
  }
}

void ViewerPipeline::on_state(const msg::State& state) {
  if (!inputs_complete()) {
    waiting_.emplace_back(state);
    return;
  }
  history_.add(from_msg(state));
}

void ViewerPipeline::on_rotor_cmd(const msg::RotorCmd& cmd) {
  if (!inputs_complete()) {
    waiting_.emplace_back(cmd);
    return;
  }
  rotor_stream_ = true;
  history_.add(from_msg(cmd), rotors_);
}

void ViewerPipeline::on_field_slice(const msg::FieldSlice& slice) {
  if (!inputs_complete()) {
    waiting_.emplace_back(slice);
    return;
  }
  if (mode_ == FrameSource::state) return;  // decided already: this run draws from the state
  field_stream_ = true;
  try {
    std::optional<CompleteField> field = assembler_.add(slice);
    if (!field) return;
    // A complete step makes older incomplete ones hopeless (a block was lost on the way).
    stats_.slices_refused += static_cast<std::int64_t>(assembler_.drop_before(field->step));
    const std::int64_t index = stats_.fields_complete++;
    if (index % std::max(1, config_.render_every) != 0) return;
    ready_.emplace(field->step, std::move(*field));
  } catch (const std::invalid_argument& e) {
    ++stats_.slices_refused;
    spdlog::warn("viewer: {}", e.what());
  }
}

bool ViewerPipeline::drawable(std::int64_t step) const {
  return history_.last_body_step() >= step && (!rotor_stream_ || history_.last_rotor_step() >= step);
}

void ViewerPipeline::pump(bool flush) {
  // Frames follow the fields if any field arrives before state step `decide_after_steps`,
  // else the state: decided once, on step numbers only, so live and replay decide alike.
  if (mode_ == FrameSource::undecided) {
    if (field_stream_) mode_ = FrameSource::field;
    else if (history_.last_body_step() >= decide_after_steps || flush) mode_ = FrameSource::state;
    else return;
  }
  if (mode_ == FrameSource::field) {
    // The newest drawable field; live, older drawable ones are dropped.
    auto newest = ready_.end();
    for (auto it = ready_.begin(); it != ready_.end(); ++it) {
      if (drawable(it->first) || flush) newest = it;
    }
    if (newest == ready_.end()) return;
    const auto stop = std::next(newest);  // stays valid while the entries before it are erased
    for (auto it = ready_.begin(); it != stop;) {
      if (live_mode_ && it != newest) {
        ++stats_.frames_dropped;
      } else {
        draw(it->first, &it->second);
      }
      it = ready_.erase(it);
    }
  } else {
    // No field: a frame every 1 / (fps dt) steps of state, so the video runs in real time.
    const double dt = run_info_ && run_info_->dt_s() > 0.0 ? run_info_->dt_s() : 1.0 / config_.fps;
    const std::int64_t every = std::max<std::int64_t>(1, std::llround(1.0 / (config_.fps * dt)));
    std::int64_t last = history_.last_body_step();
    if (rotor_stream_ && !flush) last = std::min(last, history_.last_rotor_step());
    if (next_state_frame_ > last) return;
    std::int64_t step = next_state_frame_ + (last - next_state_frame_) / every * every;
    if (!live_mode_) step = next_state_frame_;
    for (; step <= last; step += every) {
      if (live_mode_) stats_.frames_dropped += (step - next_state_frame_) / every;
      if (history_.body_at(step) != nullptr) draw(step, nullptr);
      next_state_frame_ = step + every;
    }
  }
  if (stats_.frames_dropped > dropped_logged_ && std::chrono::steady_clock::now() - last_drop_log_ > std::chrono::seconds(5)) {
    spdlog::warn("viewer: behind the flight, dropped {} frames so far (drawn {}, {:.0f} ms per frame)", stats_.frames_dropped,
                 stats_.frames_rendered, stats_.mean_frame_ms);
    dropped_logged_ = stats_.frames_dropped;
    last_drop_log_ = std::chrono::steady_clock::now();
  }
}

void ViewerPipeline::draw(std::int64_t step, const CompleteField* field) {
  const auto start = std::chrono::steady_clock::now();
  const SceneInputs in = scene_inputs(step, field, history_, rotors_, surface_, run_info_);
  const SceneFrame scene = builder_.build(in);
  renderer_->render(scene, frame_);
  draw_overlays(scene, frame_);
  if (video_) video_->write(frame_);
  if (live_ != nullptr) {
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", frame_, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80});
    live_->publish_jpeg(std::move(jpeg));
    live_->set_status_json(status_json());
  }
  for (const FrameSink& sink : sinks_) sink(step, frame_);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  total_frame_ms_ += ms;
  ++stats_.frames_rendered;
  stats_.mean_frame_ms = total_frame_ms_ / static_cast<double>(stats_.frames_rendered);
  stats_.last_step = step;
  if (const BodySample* b = history_.body_at(step)) stats_.last_time_s = b->time_s;
}

void ViewerPipeline::finish() {
  if (!waiting_.empty()) {  // the inputs are over before run_info or the surface it announced
    spdlog::warn("viewer: the inputs ended without {}; drawing what came", run_info_ ? "the surface mesh run_info announced" : "run_info");
    inputs_over_ = true;
    release_waiting();
  }
  pump(true);
  if (video_) video_->close();
}

std::string ViewerPipeline::status_json() const {
  char text[512];
  std::snprintf(text, sizeof text,
                "{\"run_id\": \"%s\", \"last_step\": %lld, \"sim_time_s\": %.3f, \"frames_rendered\": %lld, "
                "\"frames_dropped\": %lld, \"fields_complete\": %lld, \"ms_per_frame\": %.1f, \"renderer\": \"%s\"}",
                run_info_ ? run_info_->run_id().c_str() : "", static_cast<long long>(stats_.last_step), stats_.last_time_s,
                static_cast<long long>(stats_.frames_rendered), static_cast<long long>(stats_.frames_dropped),
                static_cast<long long>(stats_.fields_complete), stats_.mean_frame_ms, context_.description().c_str());
  return text;
}

}  // namespace flightsim::viewer
