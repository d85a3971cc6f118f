// The wall-clock and processor time of consecutive stages (internal).
#pragma once

#include <chrono>
#include <ctime>

namespace foothold::internal {

class StageClock {
 public:
  StageClock() : wall_(Clock::now()), cpu_(std::clock()) {}
  // Sets *wall_s and *cpu_s to the seconds since construction (or the last Stop), and restarts:
  // wall-clock time on the steady clock, processor time of the whole process (every thread).
  void Stop(double* wall_s, double* cpu_s) {
    const Clock::time_point wall = Clock::now();
    const std::clock_t cpu = std::clock();
    *wall_s = std::chrono::duration<double>(wall - wall_).count();
    *cpu_s = static_cast<double>(cpu - cpu_) / CLOCKS_PER_SEC;
    wall_ = wall;
    cpu_ = cpu;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point wall_;
  std::clock_t cpu_;
};

}  // namespace foothold::internal
