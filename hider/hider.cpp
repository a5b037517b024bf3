#include "hider/hider.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <exception>

namespace hider {

Hider::Hider(const FrameOptions& options, const std::vector<DisplaySpec>& displays) : frame_(options) {
  for (const DisplaySpec& spec : displays) {
    displays_.push_back(CreateDisplay(spec));
    SelectChannels(frame_, spec.mode);  // reject a bad mode before any file is opened
  }
}

Hider::~Hider() {
  if (open_) Abort();
}

void Hider::Open() {
  try {
    for (auto& d : displays_) d->Open(frame_);
  } catch (...) {
    for (auto& d : displays_) d->Abort();
    throw;
  }
  open_ = true;
}

void Hider::Deliver(Bucket& bucket) {
  PixelBlock block;
  bucket.Resolve(block);
  frame_.Expose(block);
  Write(std::move(block));
}

void Hider::Write(PixelBlock&& block) {
  // A display that takes buckets from several threads at once (a TIFF,
  // compressing its strips in parallel) takes this one here, now.
  bool queued = false;
  for (auto& d : displays_) {
    if (d->ConcurrentWrites()) d->WriteBucket(block);
    else queued = true;
  }
  if (!queued) return;
  {
    std::lock_guard<std::mutex> lock(queueMutex_);
    queue_.push_back(std::move(block));
  }
  Drain();
}

void Hider::WriteQueued() {
  for (;;) {
    PixelBlock next;
    {
      std::lock_guard<std::mutex> lock(queueMutex_);
      if (queue_.empty()) return;
      next = std::move(queue_.front());
      queue_.pop_front();
    }
    for (auto& d : displays_)
      if (!d->ConcurrentWrites()) d->WriteBucket(next);
  }
}

void Hider::Drain() {
  for (;;) {
    std::unique_lock<std::mutex> writing(mutex_, std::try_to_lock);
    if (!writing.owns_lock()) return;  // the thread writing takes what is queued
    WriteQueued();
    writing.unlock();
    // A block queued after the last look and before the unlock: look again.
    std::lock_guard<std::mutex> lock(queueMutex_);
    if (queue_.empty()) return;
  }
}

void Hider::Close() {
  if (!open_) return;
  {
    // Whatever is still queued (no thread writes any more).
    std::lock_guard<std::mutex> writing(mutex_);
    WriteQueued();
  }
  open_ = false;
  std::exception_ptr first;
  for (auto& d : displays_) {
    try {
      d->Close();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

void Hider::Abort() {
  open_ = false;
  {
    std::lock_guard<std::mutex> lock(queueMutex_);
    queue_.clear();
  }
  for (auto& d : displays_) d->Abort();
}

int Hider::Render(const std::function<void(Bucket&)>& fill, const std::atomic<bool>* cancel) {
  if (!open_) Open();
  const int bx = frame_.BucketsX(), by = frame_.BucketsY();
  std::atomic<int> delivered{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  std::atomic<bool> failed{false};
  tbb::enumerable_thread_specific<std::unique_ptr<Bucket>> buckets;
  tbb::parallel_for(0, bx * by, [&](int index) {
    if (failed.load() || (cancel && cancel->load())) return;
    std::unique_ptr<Bucket>& bucket = buckets.local();
    if (!bucket) bucket = std::make_unique<Bucket>(frame_);
    try {
      bucket->Reset(index % bx, index / bx);
      fill(*bucket);
      Deliver(*bucket);
      ++delivered;
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  });
  if (failure) {
    Abort();
    std::rethrow_exception(failure);
  }
  Close();
  return delivered.load();
}

}  // namespace hider
