#pragma once
// A run's frame files written off the frame loop (issue 22, docs/design/0037): a component formats
// a frame's file from the map of that frame, hands the bytes over, and the frame goes on while one
// thread writes them with write_atomically (temporary, fsync, rename), in the order they came.
// The engine owns it, waits for it before a checkpoint and before the run's end, and turns its
// first failure into the run's failure at the frame and component that made the file.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace morphomap {

/// A file the writer could not write: which, made by which component at which frame, and why.
struct WriteFailure {
  std::filesystem::path file;
  long long frame = 0;
  std::string instance;
  std::string message;  // WriteError's: names the file and the reason
};

class BackgroundWriter {
 public:
  /// 256 MiB: a 512 x 512 OBJ frame is 15 MB, a 1000 x 1000 one about 60 MB.
  static constexpr std::size_t kDefaultPendingBytes = std::size_t{256} << 20;

  /// `max_pending_bytes` bounds the bytes queued and being written; a file larger than it is
  /// still taken, alone.
  explicit BackgroundWriter(std::size_t max_pending_bytes = kDefaultPendingBytes);
  /// Writes what is queued (whole frames made before), then stops the thread.
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  /// Copies `bytes` into a buffer of the writer's (reused from file to file) and queues it for
  /// `file`; waits while the queue is full. After a failure nothing more is written: queued and
  /// later files are dropped, so no file of a frame after the failing one appears.
  void write(const std::filesystem::path& file, std::string_view bytes, long long frame,
             const std::string& instance);
  /// Waits until every queued file is written (or dropped after a failure); the first failure.
  std::optional<WriteFailure> finish();
  /// Whether a write has failed, without waiting (the engine checks it after each component).
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  std::optional<WriteFailure> failure() const;

  std::size_t max_pending_bytes() const { return max_pending_bytes_; }
  /// The most bytes that were pending at once: what the bound held the memory to.
  std::size_t peak_pending_bytes() const;

 private:
  struct Job {
    std::filesystem::path file;
    std::string bytes;
    long long frame = 0;
    std::string instance;
  };
  void loop();
  void write_one(Job& job);
  std::string spare_buffer();  // under lock

  const std::size_t max_pending_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;  // a job queued, written, or the writer stopping
  std::deque<Job> queue_;
  std::vector<std::string> spare_;  // buffers of written files, for the next ones
  std::size_t pending_bytes_ = 0;   // queued and being written
  std::size_t peak_bytes_ = 0;
  bool busy_ = false;  // a job is being written
  bool stopping_ = false;
  std::optional<WriteFailure> failure_;
  std::atomic<bool> failed_{false};
  std::thread thread_;  // last: started once everything above is made
};

}  // namespace morphomap
