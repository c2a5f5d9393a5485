#pragma once
// What one page's WebSocket still has to send. Text goes out in order. A binary geometry frame
// replaces the unsent frames before it whose content it covers (frame_geometry.hpp: connectivity
// none < corner patch < full, and colours), so a slow page skips frames rather than queueing them
// without bound, yet never loses faces or colours it needs; the newest frame (the run's last one
// too) always reaches the page. At most three frames wait: one with full connectivity, one with
// colours or a patch, and the newest.

#include <cstddef>
#include <deque>
#include <memory>
#include <string>

#include "studio/frame_geometry.hpp"

namespace morphomap::host::studio {

class OutgoingQueue {
 public:
  struct Message {
    bool binary = false;
    std::string text;
    std::shared_ptr<const std::string> bytes;
    FrameContent content;
  };

  void push_text(std::string json) { queue_.push_back({false, std::move(json), nullptr, {}}); }

  /// Returns the number of unsent binary frames dropped for this one.
  std::size_t push_binary(std::shared_ptr<const std::string> bytes, FrameContent content) {
    std::size_t dropped = 0;
    for (auto it = queue_.begin() + (sending_ ? 1 : 0); it != queue_.end();) {
      if (it->binary && covers(content, it->content)) {
        it = queue_.erase(it);
        ++dropped;
      } else {
        ++it;
      }
    }
    queue_.push_back({true, {}, std::move(bytes), content});
    return dropped;
  }

  /// Whether a page that gets `newer` no longer needs `older` (patches are cumulative).
  static bool covers(FrameContent newer, FrameContent older) {
    return newer.connectivity >= older.connectivity && (newer.colours || !older.colours);
  }

  /// The next message to send, marked as being sent (it is no longer replaced); null when none
  /// or one is being sent already.
  const Message* start_sending() {
    if (sending_ || queue_.empty()) return nullptr;
    sending_ = true;
    return &queue_.front();
  }
  /// The message being sent is gone; returns whether it was binary.
  bool sent() {
    const bool binary = queue_.front().binary;
    queue_.pop_front();
    sending_ = false;
    return binary;
  }
  /// Drops everything; returns the number of binary frames dropped.
  std::size_t clear() {
    std::size_t binaries = 0;
    for (const auto& m : queue_) binaries += m.binary;
    queue_.clear();
    sending_ = false;
    return binaries;
  }

  bool empty() const { return queue_.empty(); }
  const std::deque<Message>& messages() const { return queue_; }

 private:
  std::deque<Message> queue_;
  bool sending_ = false;
};

}  // namespace morphomap::host::studio
