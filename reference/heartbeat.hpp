// The oracles' heartbeat: how far the running oracle is, for `nhmd check`'s progress on stderr
// (README, nhmd check). check_mesh installs CheckOptions::heartbeat around each oracle
// (ScopedHeartbeat); an oracle calls heartbeat(stage, done, total) in its long loops. Without a
// sink it does nothing (a load and a branch). Output only: nothing is decided by it, and the
// report does not change. Call it from the thread that runs the check (the overlap oracle's
// second thread does not).
#pragma once
#include <cstddef>
#include <functional>
#include <string_view>

namespace nhmd::ref {

/// (oracle, stage, done, total): total 0 when the stage's size is not known beforehand.
using HeartbeatSink = std::function<void(std::string_view oracle, std::string_view stage, std::size_t done,
                                         std::size_t total)>;

/// Reports that the running oracle's `stage` has done `done` of `total` items; only every 4096th
/// item reaches the sink (done % 4096 == 0: a stage's start always does).
void heartbeat(std::string_view stage, std::size_t done = 0, std::size_t total = 0);

/// Sends the heartbeats of `oracle` to `sink` (empty: nowhere) while it lives; restores the previous one.
class ScopedHeartbeat {
 public:
  ScopedHeartbeat(std::string_view oracle, const HeartbeatSink& sink);
  ~ScopedHeartbeat();
  ScopedHeartbeat(const ScopedHeartbeat&) = delete;
  ScopedHeartbeat& operator=(const ScopedHeartbeat&) = delete;

 private:
  std::string_view previous_oracle_;
  const HeartbeatSink* previous_sink_;
};

}  // namespace nhmd::ref
