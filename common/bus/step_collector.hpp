// SPDX-License-Identifier: MIT
// "Wait for the message of step n from these peers" (DESIGN §2): gathers one message per
// peer for a given step, keeps messages of later steps for later, and on timeout names
// exactly who is missing. Every message carries its step; nothing is guessed.
// A step that takes longer than the timeout (a solver turning resolved rotors in substeps)
// is not a missing peer: while any other process of the run says on the status topic that it
// is "computing", the wait goes on, and it times out `timeout` after the last such word.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bus/reader.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::bus {

// A peer did not deliver in time. what(): "timed out after 10 s waiting for forces of
// step 42 from solver_rank_1 (have: solver_rank_0)".
class PeerTimeout : public std::runtime_error {
 public:
  PeerTimeout(const std::string& text, std::vector<std::string> missing)
      : std::runtime_error(text), missing_(std::move(missing)) {}
  [[nodiscard]] const std::vector<std::string>& missing() const noexcept { return missing_; }

 private:
  std::vector<std::string> missing_;
};

// A message broke the protocol (two different messages of one step from one peer, an unknown peer).
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT/SIGTERM arrived while waiting.
class StopRequested : public std::runtime_error {
 public:
  StopRequested() : std::runtime_error("stop requested by signal") {}
};

template <class Msg>
class StepCollector {
 public:
  // peer_of(msg) gives the index of the sender in `peers` (e.g. msg.rank()).
  StepCollector(Participant& participant, std::vector<std::string> peers,
                std::function<std::size_t(const Msg&)> peer_of)
      : reader_(participant), status_(participant), self_(participant.options().who), peers_(std::move(peers)),
        peer_of_(std::move(peer_of)) {}

  // One message of `step` from every peer, in peer order. Messages of earlier steps are
  // dropped (a late joiner is sent the writer's history); later ones are kept.
  std::vector<Msg> wait(std::int64_t step, std::chrono::milliseconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (auto ready = take_complete(step)) return std::move(*ready);
      if (util::stop_now()) throw StopRequested();
      note_computing();
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        if (now - last_computing_ >= timeout) throw timeout_error(step, timeout);
        deadline = last_computing_ + timeout;
      }
      const auto slice = std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(50));
      if (auto sample = reader_.pop(std::chrono::duration_cast<std::chrono::milliseconds>(slice) +
                                    std::chrono::milliseconds(1))) {
        file(std::move(*sample), step);
      }
    }
  }

  // Files whatever has arrived without waiting and forgets steps before `step`: for a
  // collector that is only waited on now and then, so that its queue does not grow.
  void discard_before(std::int64_t step) {
    while (auto sample = reader_.pop(std::chrono::milliseconds(0))) file(std::move(*sample), step);
    note_computing();  // keeps the status queue short
    pending_.erase(pending_.begin(), pending_.lower_bound(step));
  }

  [[nodiscard]] Reader<Msg>& reader() noexcept { return reader_; }

 private:
  // Status samples so far: the latest time another process said it is computing.
  void note_computing() {
    while (auto st = status_.pop(std::chrono::milliseconds(0)))
      if (st->state() == "computing" && st->who() != self_) last_computing_ = std::chrono::steady_clock::now();
  }

  void file(Msg&& sample, std::int64_t current) {
    const std::int64_t step = sample.step();
    if (step < current) return;
    const std::size_t peer = peer_of_(sample);
    if (peer >= peers_.size()) {
      throw ProtocolError(topic_name(Wire<Msg>::topic) + ": message from unknown peer index " + std::to_string(peer));
    }
    auto& slot = pending_[step];
    if (slot.empty()) slot.resize(peers_.size());
    if (slot[peer]) {
      // A service that rejoined the run sends its last message again (DESIGN §2): the same
      // bytes are no fault; a different message of the same step is.
      if (*slot[peer] == sample) return;
      throw ProtocolError(topic_name(Wire<Msg>::topic) + ": step " + std::to_string(step) + " received twice from " +
                          peers_[peer]);
    }
    slot[peer] = std::move(sample);
  }

  std::optional<std::vector<Msg>> take_complete(std::int64_t step) {
    pending_.erase(pending_.begin(), pending_.lower_bound(step));
    auto it = pending_.find(step);
    if (it == pending_.end()) return std::nullopt;
    for (const auto& slot : it->second) {
      if (!slot) return std::nullopt;
    }
    std::vector<Msg> out;
    out.reserve(peers_.size());
    for (auto& slot : it->second) out.push_back(std::move(*slot));
    pending_.erase(it);
    return out;
  }

  PeerTimeout timeout_error(std::int64_t step, std::chrono::milliseconds timeout) const {
    std::vector<std::string> missing, have;
    const auto it = pending_.find(step);
    for (std::size_t p = 0; p < peers_.size(); ++p) {
      const bool got = it != pending_.end() && it->second[p].has_value();
      (got ? have : missing).push_back(peers_[p]);
    }
    auto join = [](const std::vector<std::string>& names) {
      std::string text;
      for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
      return text.empty() ? std::string("none") : text;
    };
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3g", std::chrono::duration<double>(timeout).count());
    return PeerTimeout("timed out after " + std::string(seconds) + " s waiting for " +
                           std::string(topic_spec(Wire<Msg>::topic).name) + " of step " + std::to_string(step) +
                           " from " + join(missing) + " (have: " + join(have) + ")",
                       missing);
  }

  Reader<Msg> reader_;
  Reader<msg::Status> status_;
  std::string self_;
  std::chrono::steady_clock::time_point last_computing_{};
  std::vector<std::string> peers_;
  std::function<std::size_t(const Msg&)> peer_of_;
  std::map<std::int64_t, std::vector<std::optional<Msg>>> pending_;
};

}  // namespace flightsim::bus
