// Checks remembered.
#include "control/check_memo.h"

#include <algorithm>

namespace qtree::control {

namespace {

// Raw bytes of the values, appended to a key.
template <class T>
void Put(std::string* key, const T& value) {
  key->append(reinterpret_cast<const char*>(&value), sizeof(value));
}

void PutArm(std::string* key, const sim::ArmVector& q) {
  for (int k = 0; k < sim::kArmDof; ++k) Put(key, q[k]);
}

// The fingers' joints, which place the finger capsules.
void PutHand(std::string* key, const Stpik& stpik) {
  for (double x : stpik.kinematics()->HandPositions()) Put(key, x);
}

bool SameShape(const sim::ObstacleShape& a, const sim::ObstacleShape& b) {
  return a.kind == b.kind && a.name == b.name && a.a_W == b.a_W && a.b_W == b.b_W && a.radius == b.radius &&
         a.R_WB == b.R_WB && a.half == b.half && a.height == b.height;
}

// Whether the obstacle stayed out of every solve of the stored run and above its reported
// smallest clearance.
bool OutOfReach(const sim::ObstacleShape& o, const SweptVolume& swept, double above) {
  Eigen::Vector3d centre;
  double radius = 0.0;
  if (!ObstacleBound(o, &centre, &radius)) return false;  // the table is always measured
  return swept.LowerDistance(centre, radius) > above;
}

}  // namespace

const TrackResult* CheckMemo::Find(const std::string& key, const Stpik& stpik) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  const std::vector<sim::ObstacleShape>& now = stpik.obstacles();
  for (auto e = it->second.rbegin(); e != it->second.rend(); ++e) {
    if (e->obstacles.size() != now.size()) continue;
    const double above = std::max(stpik.ObstacleReach(), e->result.min_obstacle_distance) + 1e-6;
    bool same = true;
    for (size_t i = 0; i < now.size() && same; ++i) {
      const sim::ObstacleShape& was = e->obstacles[i];
      if (SameShape(was, now[i])) continue;
      same = was.name == now[i].name && OutOfReach(was, e->swept, above) && OutOfReach(now[i], e->swept, above);
    }
    if (same) return &e->result;
  }
  return nullptr;
}

void CheckMemo::Store(const std::string& key, const Stpik& stpik, const TrackResult& r, SweptVolume swept) {
  if (max_bytes_ == 0) return;
  Entry e;
  e.id = next_id_++;
  e.obstacles = stpik.obstacles();
  e.swept = std::move(swept);
  e.result = r;
  if (!e.result.q.empty()) e.result.q.erase(e.result.q.begin(), e.result.q.end() - 1);
  e.bytes = key.size() + e.swept.bytes() + e.obstacles.size() * (sizeof(sim::ObstacleShape) + 16) +
            sizeof(Entry) + e.result.reason.size() + 64;
  bytes_ += e.bytes;
  order_.emplace_back(key, e.id);
  entries_[key].push_back(std::move(e));
  while (bytes_ > max_bytes_ && !order_.empty()) {
    const std::string old_key = order_.front().first;
    const uint64_t id = order_.front().second;
    order_.pop_front();
    auto it = entries_.find(old_key);
    if (it == entries_.end()) continue;
    std::vector<Entry>& list = it->second;
    const auto gone = std::find_if(list.begin(), list.end(), [&](const Entry& x) { return x.id == id; });
    if (gone != list.end()) {
      bytes_ -= gone->bytes;
      list.erase(gone);
    }
    if (list.empty()) entries_.erase(it);
  }
}

TrackResult CheckMemo::Remembered(const std::string& key, const Stpik& stpik,
                                  const std::function<TrackResult(SweptVolume*)>& run) {
  if (const TrackResult* known = Find(key, stpik)) {
    ++hits_;
    return *known;
  }
  ++misses_;
  SweptVolume swept;
  TrackResult r = run(&swept);
  Store(key, stpik, r, std::move(swept));
  return r;
}

TrackResult CheckMemo::Check(Stpik& stpik, const sim::ArmVector& q0, const CartesianPath& path) {
  std::string key = "path";
  PutHand(&key, stpik);
  PutArm(&key, q0);
  for (const Waypoint& w : path.waypoints()) {
    Put(&key, w.t);
    for (int k = 0; k < 3; ++k) Put(&key, w.p[k]);
    Put(&key, w.q.w()), Put(&key, w.q.x()), Put(&key, w.q.y()), Put(&key, w.q.z());
  }
  return Remembered(key, stpik, [&](SweptVolume* swept) { return control::Check(stpik, q0, path, swept); });
}

TrackResult CheckMemo::CheckJointLine(Stpik& stpik, const sim::ArmVector& q0, const sim::ArmVector& q1,
                                      double speed) {
  std::string key = "line";
  PutHand(&key, stpik);
  PutArm(&key, q0);
  PutArm(&key, q1);
  Put(&key, speed);
  return Remembered(key, stpik,
                    [&](SweptVolume* swept) { return control::CheckJointLine(stpik, q0, q1, speed, swept); });
}

}  // namespace qtree::control
