// Images written as PNG files by worker threads while the caller draws the next ones.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "render/image.h"

namespace qtree::render {

// A bounded queue of images and the threads that encode them: Write() hands an image over
// (waiting while `max_queued` are waiting already), Finish() waits for every one to be
// written and rethrows the first error of a worker. Memory stays bounded by the queue.
class PngPool {
 public:
  // `threads` workers (at least one), compression `level` (zlib's 0-9).
  PngPool(int threads, size_t max_queued, int level);
  ~PngPool();  // writes what is queued, then stops the workers
  PngPool(const PngPool&) = delete;
  PngPool& operator=(const PngPool&) = delete;

  // Queues `image` to be written to `path`; false when a worker failed (Finish() says why).
  bool Write(Image image, std::string path);
  // Waits until every queued image is written; throws the first worker's error.
  void Finish();

 private:
  void Work();
  void Stop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<Image, std::string>> queue_;
  bool stopping_ = false;
  std::exception_ptr failed_;
  size_t max_queued_;
  int level_;
  std::vector<std::thread> workers_;
};

}  // namespace qtree::render
