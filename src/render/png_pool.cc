// Images written as PNG files by worker threads.
#include "render/png_pool.h"

#include <algorithm>

namespace qtree::render {

PngPool::PngPool(int threads, size_t max_queued, int level) : max_queued_(std::max<size_t>(1, max_queued)), level_(level) {
  for (int t = 0; t < std::max(1, threads); ++t) workers_.emplace_back([this] { Work(); });
}

PngPool::~PngPool() { Stop(); }

void PngPool::Work() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;
    auto [image, path] = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    lock.unlock();
    try {
      WritePng(image, path, level_);
    } catch (...) {
      lock.lock();
      if (!failed_) failed_ = std::current_exception();
      stopping_ = true;
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

bool PngPool::Write(Image image, std::string path) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || stopping_; });
  if (stopping_) return false;
  queue_.emplace_back(std::move(image), std::move(path));
  changed_.notify_all();
  return true;
}

void PngPool::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& w : workers_) {
    if (w.joinable()) w.join();
  }
}

void PngPool::Finish() {
  Stop();
  if (failed_) std::rethrow_exception(failed_);
}

}  // namespace qtree::render
