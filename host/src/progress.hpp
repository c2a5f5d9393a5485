#pragma once
// Run progress: a bar that redraws itself on a terminal (frame, frames/s, ETA), plain lines
// otherwise (a log file, CI).

#include <chrono>
#include <cstdio>
#include <ostream>

#include <unistd.h>

#include "morphomap/host/engine.hpp"

namespace morphomap::host {

class Progress {
 public:
  Progress(std::ostream* out, long long total)
      : out_(out), total_(total), tty_(out && ::isatty(STDOUT_FILENO)), start_(std::chrono::steady_clock::now()) {}

  void frame(const FrameRecord& r) {
    if (!out_) return;
    ++done_;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done_) / seconds : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
    char line[200];
    if (tty_) {
      const int width = 30;
      const int filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
      std::snprintf(line, sizeof line, "\r[%-*.*s] frame %lld (%lld/%lld)  %.1f frames/s  ETA %.0fs ", width, filled,
                    "##############################", r.frame, done_, total_, rate, eta);
      *out_ << line << std::flush;
    } else {
      std::snprintf(line, sizeof line, "frame %lld: %zu darts, %zu components, %llu unsews, %llu sews\n", r.frame,
                    r.darts, r.cells.empty() ? std::size_t{0} : r.cells.back(),
                    static_cast<unsigned long long>(r.events.unsews), static_cast<unsigned long long>(r.events.sews));
      *out_ << line;
    }
  }
  void done() {
    if (out_ && tty_) *out_ << "\n";
  }

 private:
  std::ostream* out_;
  long long total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  long long done_ = 0;
};

}  // namespace morphomap::host
