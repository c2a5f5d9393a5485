// @helpers
#include <stdexcept>

// @process
if (frame.current == param.at) throw std::runtime_error("deliberate failure");
