// @helpers
#include <chrono>

// @process
// A mark between two steps of a line: the benchmark subtracts consecutive marks to time the
// components between them through the real engine, which itself only times whole lines.
out.seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
