#include "morphomap/io/background_writer.hpp"

#include <algorithm>
#include <exception>
#include <utility>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

BackgroundWriter::BackgroundWriter(std::size_t max_pending_bytes)
    : max_pending_bytes_(max_pending_bytes), thread_([this] { loop(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::string BackgroundWriter::spare_buffer() {
  if (spare_.empty()) return {};
  std::string buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

void BackgroundWriter::write(const std::filesystem::path& file, std::string_view bytes,
                             long long frame, const std::string& instance) {
  Job job{file, {}, frame, instance};
  {
    std::unique_lock lock(mutex_);
    // room for it, or nothing else pending: a file larger than the bound goes alone
    changed_.wait(lock, [&] {
      return failure_ || pending_bytes_ == 0 || pending_bytes_ + bytes.size() <= max_pending_bytes_;
    });
    if (failure_) return;  // the engine reports the failure; later frames are not written
    pending_bytes_ += bytes.size();
    peak_bytes_ = std::max(peak_bytes_, pending_bytes_);
    job.bytes = spare_buffer();
  }
  job.bytes.assign(bytes);  // outside the lock: the thread goes on writing meanwhile
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(job));
  }
  changed_.notify_all();
}

void BackgroundWriter::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, with everything written
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    if (!failure_) {
      lock.unlock();
      write_one(job);
      lock.lock();
    }
    busy_ = false;
    pending_bytes_ -= job.bytes.size();
    job.bytes.clear();  // keeps its capacity for a later file
    spare_.push_back(std::move(job.bytes));
    changed_.notify_all();
  }
}

void BackgroundWriter::write_one(Job& job) {
  try {
    write_atomically(job.file, std::string_view(job.bytes));
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    failure_ = WriteFailure{job.file, job.frame, job.instance, e.what()};
    failed_.store(true, std::memory_order_release);
  }
}

std::optional<WriteFailure> BackgroundWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
  return failure_;
}

std::optional<WriteFailure> BackgroundWriter::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

std::size_t BackgroundWriter::peak_pending_bytes() const {
  std::lock_guard lock(mutex_);
  return peak_bytes_;
}

}  // namespace morphomap
