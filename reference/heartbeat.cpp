// heartbeat.hpp. Plain C++.
#include "reference/heartbeat.hpp"

namespace nhmd::ref {
namespace {
const HeartbeatSink* g_sink = nullptr;  // the running check's (one check at a time per process)
std::string_view g_oracle;
}  // namespace

void heartbeat(std::string_view stage, std::size_t done, std::size_t total) {
  if (g_sink == nullptr || (done & 4095) != 0) return;
  (*g_sink)(g_oracle, stage, done, total);
}

ScopedHeartbeat::ScopedHeartbeat(std::string_view oracle, const HeartbeatSink& sink)
    : previous_oracle_(g_oracle), previous_sink_(g_sink) {
  g_oracle = oracle;
  g_sink = sink ? &sink : nullptr;
}

ScopedHeartbeat::~ScopedHeartbeat() {
  g_oracle = previous_oracle_;
  g_sink = previous_sink_;
}

}  // namespace nhmd::ref
