// Timing of the insertion's phases into InsertReport::timings, with progress messages.
#pragma once
#include <algorithm>
#include <chrono>
#include <string>

#include "insert/insert.hpp"

namespace nhmd::insert {

class Phases {
 public:
  Phases(InsertReport& r, const InsertOptions& o) : report_(r), options_(o) {}
  Phases(const Phases&) = delete;
  Phases& operator=(const Phases&) = delete;
  ~Phases() { stop(); }
  /// Starts phase `name`; progress shows `label` if given (the phase's time goes to `name`).
  void start(std::string name, const std::string& label = {}) {
    stop();
    if (options_.progress) options_.progress(label.empty() ? name : label);
    name_ = std::move(name);
    begin_ = std::chrono::steady_clock::now();
  }
  void stop() {
    if (name_.empty()) return;
    const std::chrono::duration<double> d = std::chrono::steady_clock::now() - begin_;
    // A phase run again (a connection redone after make_room) adds to its first entry.
    auto it = std::find_if(report_.timings.begin(), report_.timings.end(),
                           [&](const PhaseTime& p) { return p.phase == name_; });
    if (it == report_.timings.end())
      report_.timings.push_back({name_, d.count()});
    else
      it->seconds += d.count();
    name_.clear();
  }

 private:
  InsertReport& report_;
  const InsertOptions& options_;
  std::string name_;
  std::chrono::steady_clock::time_point begin_;
};

class InsertionContext;

/// The pipeline of volume targets (paper 3.3; insert_volume.cpp): S', the removal, S'', the
/// front, the self-check, the output. Fills result.
void insert_volume(InsertionContext& ctx, const InsertOptions& options, Phases& phases, InsertResult& result);

}  // namespace nhmd::insert
