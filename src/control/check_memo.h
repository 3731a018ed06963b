// Checks remembered: a check asked again with the same inputs in a world that differs only where
// the arm never came near gives the stored result without solving again.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "control/tracker.h"

namespace qtree::control {

// Exact reuse: a solve reads an obstacle only when the bounding spheres of it and of some capsule
// are within Stpik::ObstacleReach() (else it only lowers the reported smallest clearance). So a
// check whose start, path and obstacles are the same but for obstacles that stayed out of reach
// of everywhere the stored run's arm went, before and after their change, and farther than its
// reported smallest clearance, makes the same solves, bit for bit: its result is the stored one
// (with only the last configuration of `q` kept, the one later stages start from: so not for a
// check an execution follows, which reads every configuration to see what the arm comes near).
class CheckMemo {
 public:
  // Holds at most about `max_bytes` (the oldest checks go first); 0 remembers nothing.
  explicit CheckMemo(size_t max_bytes) : max_bytes_(max_bytes) {}

  // Check(stpik, q0, path), remembered.
  TrackResult Check(Stpik& stpik, const sim::ArmVector& q0, const CartesianPath& path);
  // CheckJointLine(stpik, q0, q1, speed), remembered.
  TrackResult CheckJointLine(Stpik& stpik, const sim::ArmVector& q0, const sim::ArmVector& q1, double speed);

  int64_t hits() const { return hits_; }
  int64_t misses() const { return misses_; }
  size_t bytes() const { return bytes_; }

 private:
  struct Entry {
    uint64_t id = 0;
    std::vector<sim::ObstacleShape> obstacles;  // the stpik's, as the check saw them
    SweptVolume swept;
    TrackResult result;  // q: its last configuration only
    size_t bytes = 0;
  };
  // The stored result for `key` valid with the stpik's present obstacles, or nullptr.
  const TrackResult* Find(const std::string& key, const Stpik& stpik) const;
  void Store(const std::string& key, const Stpik& stpik, const TrackResult& r, SweptVolume swept);
  // The stored result for `key`, else run(&swept) kept under it.
  TrackResult Remembered(const std::string& key, const Stpik& stpik,
                         const std::function<TrackResult(SweptVolume*)>& run);

  size_t max_bytes_;
  size_t bytes_ = 0;
  uint64_t next_id_ = 0;
  std::unordered_map<std::string, std::vector<Entry>> entries_;
  std::deque<std::pair<std::string, uint64_t>> order_;  // oldest first
  int64_t hits_ = 0, misses_ = 0;
};

}  // namespace qtree::control
