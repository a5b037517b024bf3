#pragma once
// The frame-level hider: a Frame, its displays, and the hand-over of
// finished buckets to them.
//
//   hider::Hider h(options, displays);   // throws on bad filter/display
//   h.Open();
//   // per bucket (any order, any thread; one Bucket per thread):
//   hider::Bucket b(h.GetFrame()); b.Reset(bx, by);
//   for grids overlapping b.SampleRegion(): b.Insert(grid);
//   h.Deliver(b);                         // resolve, expose, to every display
//   h.Close();                            // or h.Abort() on error
//
// Render() does the loop itself over TBB with a cancel flag.

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "hider/bucket.h"
#include "hider/display.h"
#include "hider/frame.h"

namespace hider {

/// Owns the frame and the displays of one render.
class Hider {
 public:
  /// Builds the frame and the drivers; throws std::invalid_argument.
  Hider(const FrameOptions& options, const std::vector<DisplaySpec>& displays);
  ~Hider();
  /// The shared frame description (create Buckets from it).
  const Frame& GetFrame() const { return frame_; }
  /// Opens every display (temporary files); throws std::runtime_error.
  void Open();
  /// Resolves a filled bucket, applies exposure and hands it to every
  /// display. Thread-safe; the resolve runs outside the lock.
  void Deliver(Bucket& bucket);
  /// Hands an exposed block to every display, taking it. Thread-safe, and
  /// never waits for another thread's writing (a display compresses as it
  /// writes): a display that takes concurrent writes (Display::
  /// ConcurrentWrites) takes the block at once; for the others a block that
  /// arrives while one is written is queued, and the thread writing takes
  /// it next (or Close does).
  void Write(PixelBlock&& block);
  /// Finishes every display and renames its file into place.
  void Close();
  /// Abandons every display; no file appears under a final name.
  void Abort();
  /// Renders every bucket with TBB: fill(bucket) inserts the grids of a
  /// reset bucket. Checks `cancel` before each bucket; buckets in flight
  /// finish, and the displays are closed with what was finished. An
  /// exception from fill aborts the displays and is rethrown. Returns the
  /// number of buckets delivered.
  int Render(const std::function<void(Bucket&)>& fill, const std::atomic<bool>* cancel = nullptr);

 private:
  /// Writes the queued blocks while no other thread does.
  void Drain();
  /// Writes the queued blocks until none is left (mutex_ held).
  void WriteQueued();

  Frame frame_;
  std::vector<std::unique_ptr<Display>> displays_;
  std::mutex mutex_;       // held while a thread writes to the displays
  std::mutex queueMutex_;  // guards queue_
  std::deque<PixelBlock> queue_;  // blocks delivered while another was written
  bool open_ = false;
};

}  // namespace hider
