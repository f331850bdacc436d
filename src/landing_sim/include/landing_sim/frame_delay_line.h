// Holds captured camera frames until their delivery time: each frame is released
// `latency` seconds after its capture (the paper's ~370 ms system latency enters the
// loop here; the simulator publishes it with header.stamp = capture time). ROS-free.
#pragma once

#include <cmath>
#include <deque>
#include <utility>
#include <vector>

namespace landing_sim {

template <typename Frame>
class FrameDelayLine {
 public:
  struct Delayed {
    double capture_time;  // s
    double due_time;      // s, when the frame is released
    Frame frame;
  };

  // A frame is due when now >= due_time - kTolerance, so that a due time that is
  // a multiple of the simulation step in exact arithmetic is not missed by rounding.
  static constexpr double kTolerance = 1e-9;

  // Queues `frame` captured at `capture_time`, released `latency_s` later. Frames
  // leave in capture order: a frame whose latency is shorter than its predecessor's
  // (e.g. at the end of a latency spike) waits for it, as in a real pipeline.
  // Returns false, and drops the frame, for a non-finite time or latency, a negative
  // latency, or a capture time older than the last queued one.
  bool push(double capture_time, double latency_s, Frame frame) {
    if (!std::isfinite(capture_time) || !std::isfinite(latency_s) || latency_s < 0.0) return false;
    if (has_last_ && capture_time < last_capture_) return false;
    double due = capture_time + latency_s;
    if (!queue_.empty() && due < queue_.back().due_time) due = queue_.back().due_time;
    queue_.push_back(Delayed{capture_time, due, std::move(frame)});
    last_capture_ = capture_time;
    has_last_ = true;
    return true;
  }

  // Removes and returns every frame due at `now`, oldest first.
  std::vector<Delayed> popDue(double now) {
    std::vector<Delayed> out;
    while (!queue_.empty() && now >= queue_.front().due_time - kTolerance) {
      out.push_back(std::move(queue_.front()));
      queue_.pop_front();
    }
    return out;
  }

  // Due time of the next frame; NaN when empty.
  double nextDueTime() const { return queue_.empty() ? NAN : queue_.front().due_time; }
  std::size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }
  // Forgets queued frames (e.g. at a trial reset); the order check restarts too.
  void clear() {
    queue_.clear();
    has_last_ = false;
  }

 private:
  std::deque<Delayed> queue_;
  double last_capture_ = 0.0;
  bool has_last_ = false;
};

}  // namespace landing_sim
