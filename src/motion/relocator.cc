// Relocating one object: the stages in a simulated world, driven by the search.
#include "motion/relocator.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "motion/physical_stages.h"
#include "motion/stages.h"

namespace qtree::motion {

namespace {

// The distance from `p` to the segment from `a` to `b` (m).
double ToSegment(const std::array<double, 2>& p, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

}  // namespace

int WaysClosedAt(const sim::World& world, const scene::SceneSpec& scene, const std::string& object,
                 const std::set<std::string>& moved, const std::array<double, 2>& slot) {
  const scene::ObjectSpec* spec = scene.Find(object);
  const double r = spec != nullptr ? spec->FootprintRadius() : 0.0;
  const GraspOptions grasp;
  const HandVolume hand = PlannerHand(world);
  const double reach = grasp.standoff + hand.Back(), half_width = hand.HalfWidth() + r;
  const double step = 2.0 * M_PI / grasp.headings;
  int closed = 0;
  std::vector<const scene::ObjectSpec*> unmoved = {&scene.target};
  for (const scene::ObjectSpec& o : scene.obstacles) {
    if (o.name != object && moved.count(o.name) == 0) unmoved.push_back(&o);
  }
  for (const scene::ObjectSpec* o : unmoved) {
    const auto p = world.BodyPosition(world.BodyId(o->name));
    const std::array<double, 2> at = {p[0], p[1]};
    const double bearing = std::atan2(at[1] - scene.robot_xy[1], at[0] - scene.robot_xy[0]);
    const double out = o->FootprintRadius() + reach;
    for (int k = -grasp.headings / 2; k <= grasp.headings / 2; ++k) {
      if (std::abs(k * step) > grasp.max_off_bearing + 1e-9) continue;
      const double yaw = bearing + k * step;
      const std::array<double, 2> end = {at[0] - out * std::cos(yaw), at[1] - out * std::sin(yaw)};
      if (ToSegment(slot, at, end) < half_width) ++closed;
    }
  }
  // the target's carry, from where it stands to p_t,f, as wide as the hand beside both footprints
  if (object != scene.target.name) {
    const auto p = world.BodyPosition(world.BodyId(scene.target.name));
    if (ToSegment(slot, {p[0], p[1]}, scene.target_place) < half_width + scene.target.FootprintRadius()) ++closed;
  }
  return closed;
}

std::vector<std::array<double, 2>> FreeDestinations(const sim::World& world, const scene::SceneSpec& scene,
                                                    const std::string& object, const std::set<std::string>& moved) {
  if (object == scene.target.name) return {scene.target_place};
  const scene::ObjectSpec* spec = scene.Find(object);
  const double r = spec != nullptr ? spec->FootprintRadius() : 0.0;
  std::vector<std::pair<int, std::array<double, 2>>> out;  // (ways closed, slot)
  for (const std::array<double, 2>& slot : scene.zone.slots) {
    bool taken = false;
    for (const scene::ObjectSpec* o : scene.Objects()) {
      if (o->name == object) continue;
      const auto p = world.BodyPosition(world.BodyId(o->name));
      taken = taken || std::hypot(p[0] - slot[0], p[1] - slot[1]) < r + o->FootprintRadius() + kSlotGap;
    }
    if (!taken) out.push_back({scene.zone.keep_ways ? WaysClosedAt(world, scene, object, moved, slot) : 0, slot});
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::array<double, 2>> slots;
  for (const auto& [closed, slot] : out) slots.push_back(slot);
  return slots;
}

std::map<std::string, std::array<double, 3>> ObjectPositions(const sim::World& world,
                                                             const scene::SceneSpec& scene) {
  std::map<std::string, std::array<double, 3>> out;
  for (const scene::ObjectSpec* o : scene.Objects()) out[o->name] = world.BodyPosition(world.BodyId(o->name));
  return out;
}

RelocationStatus JudgeOutcome(const sim::World& world, const std::string& object,
                         const std::map<std::string, std::array<double, 3>>& start,
                         double peak_z, const std::array<double, 2>& destination,
                         const RelocationOptions& options, std::string* detail, Margins* margins) {
  // every quantity first, then the verdict in the order of the checks
  std::string first_over;  // the first (by name) that moved too far, as the detail names it
  double first_moved = 0.0, moved_most = 0.0;
  for (const auto& [name, p0] : start) {
    if (name == object) continue;
    const auto p = world.BodyPosition(world.BodyId(name));
    const double moved = std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]);
    moved_most = std::max(moved_most, moved);
    if (first_over.empty() && moved > options.others_tolerance) first_over = name, first_moved = moved;
  }
  const int body = world.BodyId(object);
  const auto end = world.BodyPosition(body);
  const double rise = peak_z - start.at(object)[2];
  const double off = std::hypot(end[0] - destination[0], end[1] - destination[1]);
  const double tilt = world.BodyTilt(body) * 180.0 / M_PI;
  if (margins != nullptr) {
    margins->others_moved.Set(moved_most, options.others_tolerance);
    margins->lift.Set(rise, options.lift_min, true);
    margins->place_error.Set(off, options.place_tolerance);
    margins->placed_tilt.Set(tilt, options.max_tilt_deg);
  }
  if (!first_over.empty()) {
    *detail = first_over + " moved " + std::to_string(static_cast<int>(first_moved * 1e3)) + " mm";
    return RelocationStatus::kDisturbedOthers;
  }
  if (rise < options.lift_min) {
    *detail = "the object was not lifted";
    return RelocationStatus::kGraspSlipped;
  }
  if (off > options.place_tolerance) {
    *detail = Format("the object ended %.1f cm off its place (at most %.1f)", 1e2 * off, 1e2 * options.place_tolerance);
    return RelocationStatus::kMisplaced;
  }
  if (tilt > options.max_tilt_deg) {
    *detail = Format("the object ended tilted %.1f deg (at most %.1f)", tilt, options.max_tilt_deg);
    return RelocationStatus::kMisplaced;
  }
  return RelocationStatus::kFeasible;
}

Margins WorseOf(const Margins& a, const Margins& b) {
  Margins worst = a;
  auto visit = [&](const char*, Margin Margins::*member, double) {
    const Margin& x = b.*member;
    Margin& w = worst.*member;
    if (x.measured && (!w.measured || x.Headroom() < w.Headroom())) w = x;
  };
  Margins::Fields(visit);
  worst.held = a.held || b.held;
  return worst;
}

bool Margins::WithinBand(double band) const {
  for (const Margin* m : {&slip, &hand_turn, &lift, &others_moved, &place_error, &placed_tilt}) {
    if (m->measured && std::abs(m->Headroom()) < band) return true;
  }
  return false;
}

double Margin::Headroom() const {
  if (!measured || limit == 0.0) return 1.0;
  return at_least ? (value - limit) / limit : (limit - value) / limit;
}

const char* PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kApproach: return "approach";
    case Phase::kGrasp: return "grasp";
    case Phase::kLift: return "lift";
    case Phase::kCarry: return "carry";
    case Phase::kPlace: return "place";
    case Phase::kRetreat: return "retreat";
    case Phase::kHome: return "home";
  }
  return "?";
}

size_t CheckMemoBytes() {
  const char* text = std::getenv("QTREE_CHECK_MEMO_MB");
  if (text == nullptr) {
    // at most an eighth of the run's memory limit
    const double limit = MemoryLimit() > 0.0 ? MemoryLimit() * 1024.0 * 1024.0 / 8.0 : 1e18;
    return static_cast<size_t>(std::min(static_cast<double>(size_t{128} << 20), limit));
  }
  char* end = nullptr;
  errno = 0;
  const long mb = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || errno != 0 || mb < 0 || mb > 65536) {
    throw InputError(std::string("QTREE_CHECK_MEMO_MB: expected a whole number of MB from 0 to 65536, got '") + text + "'");
  }
  return static_cast<size_t>(mb) << 20;
}

Relocator::Relocator(const scene::SceneSpec& scene, RelocationOptions options)
    : scene_(scene), options_(std::move(options)), memo_bytes_(CheckMemoBytes()) {
  options_.stpik.Validate();
}
Relocation Relocator::Relocate(sim::World& world, const std::string& object,
                               const std::vector<std::array<double, 2>>& destinations,
                               const std::set<std::string>& settled) const {
  const scene::ObjectSpec* spec = scene_.Find(object);
  if (spec == nullptr || world.BodyId(object) < 0) {
    Relocation unknown;
    unknown.status = RelocationStatus::kUnknownObject;
    unknown.refused_at = Stage::kPlanning;
    unknown.detail = "no object named '" + object + "'";
    return unknown;
  }
  if (spec->is_fixture) {
    Relocation fixture;
    fixture.status = RelocationStatus::kUnknownObject;
    fixture.refused_at = Stage::kPlanning;
    fixture.detail = "'" + object + "' is a fixture: it is never relocated";
    return fixture;
  }
  // a fixture stays where it is: an approach it is in the way of never opens
  std::set<std::string> fixed = settled;
  for (const scene::ObjectSpec& f : scene_.fixtures) fixed.insert(f.name);
  if (kin_ == nullptr || kin_world_ != world.id()) {
    kin_ = std::make_shared<sim::ArmKinematics>(world);
    kin_world_ = world.id();
    // on the kinematic layer only: a physics run reads every configuration of its checks, and
    // after one the fingers and the objects stand a little off, so its checks seldom repeat
    memo_ = memo_bytes_ > 0 && !options_.physics && !options_.keep_checked_path
                ? std::make_shared<control::CheckMemo>(memo_bytes_)
                : nullptr;
  }
  PhysicalStages stages(scene_, options_, world, *kin_, *spec, memo_.get());
  Relocation r = SearchRelocation(stages, destinations, fixed, {options_.physics, options_.physics_attempts, options_.keep_checked_path});
  r.margins = stages.margins();
  if (r.feasible) {
    r.record = stages.TakeRecord();
    r.grip = stages.grip();
    r.record.destination = r.destination;
    r.record.control_steps = r.trajectory.size();
    if (object != scene_.target.name) r.ways_closed = WaysClosedAt(world, scene_, object, settled, r.destination);
  }
  return r;
}

}  // namespace qtree::motion
