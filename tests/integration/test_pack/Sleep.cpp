// @helpers
#include <chrono>
#include <thread>

// @process
// Slows a run down so that a test can kill it between two checkpoints.
std::this_thread::sleep_for(std::chrono::milliseconds(param.ms));
