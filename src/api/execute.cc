// Executing a plan in a reality the planner never sees, replanning from what is observed.
#include "api/execute.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>

#include "api/internal.h"
#include "api/plan.h"
#include "api/problem.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "oracle/physics_oracle.h"
#include "scene/perturb.h"

namespace qtree::api {

namespace {

constexpr double kPushed = 0.005;  // m: another object displaced by a move (the oracle's own limit)
constexpr double kOffPlace = 0.02; // m: the moved object set down off where the plan put it
constexpr double kTipped = 10.0;   // deg: an object no longer standing

// An object as observed: where it stands, its yaw and its tilt from upright.
struct Seen {
  double x = 0.0, y = 0.0, yaw = 0.0, tilt_deg = 0.0;
};

std::map<std::string, Seen> Observe(const sim::World& world, const scene::SceneSpec& s) {
  std::map<std::string, Seen> out;
  for (const scene::ObjectSpec* o : s.Objects()) {
    const int body = world.BodyId(o->name);
    const std::array<double, 3> p = world.BodyPosition(body);
    const std::array<double, 4> q = world.BodyQuat(body);  // w, x, y, z: the yaw of its x axis
    const double xx = 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]), xy = 2.0 * (q[1] * q[2] + q[0] * q[3]);
    out[o->name] = {p[0], p[1], std::atan2(xy, xx), world.BodyTilt(body) * 180.0 / M_PI};
  }
  return out;
}

// The table as observed: `base` (its shapes, its physics) with every movable object where it was
// seen, the slots an object now covers taken.
scene::SceneSpec AsObserved(const scene::SceneSpec& base, const std::map<std::string, Seen>& seen) {
  scene::SceneSpec out = base;
  for (scene::ObjectSpec* o : out.MutableObjects()) {
    if (o->is_fixture || o->fixed) continue;
    const auto it = seen.find(o->name);
    if (it == seen.end()) continue;
    o->xy = {it->second.x, it->second.y};
    o->yaw = it->second.yaw;
  }
  std::vector<std::array<double, 2>> free;
  std::vector<int> lines;
  for (size_t k = 0; k < out.zone.slots.size(); ++k) {
    const auto& slot = out.zone.slots[k];
    bool taken = false;
    for (const scene::ObjectSpec* o : out.Objects()) {
      taken = taken || std::hypot(o->xy[0] - slot[0], o->xy[1] - slot[1]) < o->FootprintRadius() + 0.03;
    }
    if (taken) continue;
    free.push_back(slot);
    lines.push_back(k < out.zone.slot_lines.size() ? out.zone.slot_lines[k] : 0);
  }
  out.zone.slots = free;
  out.zone.slot_lines = lines;
  return out;
}

void Say(const ExecuteOptions& o, const std::string& text) {
  if (!o.quiet) std::fprintf(stderr, "execute: %s\n", text.c_str());
}

// The deviations of move m seen between the observations before and after it (into m):
// another object pushed, an object tipped over, the moved one set down off its place in the plan
// (`planned`, when it was held). Returns the first object tipped over, "" for none.
std::string NoteDeviations(const std::map<std::string, Seen>& before, const std::map<std::string, Seen>& after,
                           const PlanStep* planned, ExecutedMove* m) {
  std::string tipped;
  for (const auto& [name, p] : after) {
    const Seen& was = before.at(name);
    const double moved = std::hypot(p.x - was.x, p.y - was.y);
    if (name != m->object && moved > kPushed) m->deviations.push_back(Format("%s moved %.1f mm", name.c_str(), moved * 1e3));
    if (p.tilt_deg <= kTipped) continue;
    m->deviations.push_back(Format("%s tipped over (%.0f deg)", name.c_str(), p.tilt_deg));
    if (tipped.empty()) tipped = name;
  }
  if (planned == nullptr) return tipped;
  for (const auto& [name, at] : planned->positions) {
    if (name != m->object) continue;
    const double off = std::hypot(after.at(name).x - at[0], after.at(name).y - at[1]);
    if (off > kOffPlace) m->deviations.push_back(Format("%s set down %.1f cm from where the plan put it", name.c_str(), off * 100.0));
  }
  return tipped;
}

}  // namespace

void ExecuteOptions::Validate() const {
  if (!(reality >= 0.0 && reality <= 10.0)) throw OptionError("reality", "expected 0 to 10 (the uncertainty's scale)");
  if (max_replans < 0 || max_replans > 100) throw OptionError("max_replans", "expected 0 to 100");
  if (robust < 0 || robust > 100) throw OptionError("robust", "expected 0 to 100 perturbed worlds");
  if (!(min_success >= 0.0 && min_success <= 1.0)) throw OptionError("min_success", "expected 0 to 1");
  if (min_success > 0.0 && robust == 0) throw OptionError("min_success", "needs --robust K worlds to count in");
}

ExecutionRecord Execute(const Scene& scene, const ExecuteOptions& o) {
  o.Validate();
  ExecutionRecord rec;
  rec.scene = scene.file();
  rec.world_seed = o.world_seed;
  rec.reality = o.reality;
  rec.robust = o.robust;
  rec.min_success = o.min_success;
  scene::SceneSpec believed = scene.spec();
  scene::SceneSpec reality = scene::PerturbScene(believed, o.world_seed, o.reality);
  PlanOptions po;
  po.policy = "search";
  po.quiet = true;
  po.robust = o.robust;
  po.min_success = o.min_success;
  po.world_seed = o.plan_world_seed;
  const motion::RelocationOptions relocation = MotionOptions(true, 0.0, po.adjudicate_band, po.reference_step);
  for (int round = 0;; ++round) {
    const PlanResult plan = Plan(Problem::OfScene(Scene(believed)), po);
    rec.plans.push_back(plan.sequence);
    Say(o, Format("plan %d: %s", round + 1, plan.found ? Joined(plan.sequence, " -> ").c_str() : "none"));
    if (!plan.found) {
      rec.stopped = "no plan reaches the target from the table observed";
      return rec;
    }
    oracle::PhysicsOracle world(reality, relocation, 1);
    taskplan::Sequence done;
    std::string why;
    world.ShowStateAfter(done, &why);
    std::map<std::string, Seen> before = Observe(world.world(), reality);
    bool deviated = false;
    for (size_t i = 0; i < plan.sequence.size() && !deviated; ++i) {
      ExecutedMove m;
      m.object = plan.sequence[i];
      m.plan = round;
      const taskplan::Answer a = world.Ask(done, m.object);
      m.held = a.feasible;
      m.reason = a.reason;
      if (a.feasible) done.push_back(m.object);
      world.ShowStateAfter(done, &why);
      const std::map<std::string, Seen> after = Observe(world.world(), reality);
      if (!a.feasible) m.deviations.push_back("refused in reality: " + a.reason);
      const std::string tipped = NoteDeviations(before, after, a.feasible && i < plan.steps.size() ? &plan.steps[i] : nullptr, &m);
      Say(o, Format("%s: %s%s%s", m.object.c_str(), m.held ? "held" : "refused", m.deviations.empty() ? "" : "; ",
                    Joined(m.deviations, "; ").c_str()));
      rec.moves.push_back(m);
      if (!tipped.empty()) {
        rec.stopped = tipped + " tipped over: a scene cannot say where it lies";
        return rec;
      }
      if (m.held && m.object == believed.target.name && m.deviations.empty()) {
        rec.reached = true;
        return rec;
      }
      deviated = !m.deviations.empty();
      before = after;
    }
    if (!deviated) {
      rec.stopped = "the plan ended without the target";
      return rec;
    }
    if (round == o.max_replans) {
      rec.stopped = o.max_replans == 0 ? "the table deviated from the plan (open loop: no replan)"
                                        : Format("the table still deviated after %d replans", o.max_replans);
      return rec;
    }
    believed = AsObserved(believed, before);
    reality = AsObserved(reality, before);
  }
}

std::string ExecutionRecord::ToJson() const {
  nlohmann::ordered_json j;
  j["scene"] = scene;
  j["world_seed"] = world_seed;
  j["reality"] = reality;
  if (robust > 0) j["robust"] = {{"worlds", robust}, {"min_success", min_success}};
  j["reached"] = reached;
  j["plans"] = plans;
  j["moves"] = nlohmann::ordered_json::array();
  for (const ExecutedMove& m : moves) {
    j["moves"].push_back({{"object", m.object}, {"plan", m.plan}, {"held", m.held}, {"reason", m.reason},
                          {"deviations", m.deviations}});
  }
  j["replans"] = plans.empty() ? 0 : static_cast<int>(plans.size()) - 1;
  if (!stopped.empty()) j["stopped"] = stopped;
  return j.dump(2);
}

std::string ExecutionRecord::ToText() const {
  std::string t = Format("executed %s in its world %llu (reality x%g): %s\n", scene.c_str(),
                         static_cast<unsigned long long>(world_seed), reality,
                         reached ? "the target reached its place" : ("not reached: " + stopped).c_str());
  for (size_t k = 0; k < plans.size(); ++k) {
    t += Format("  plan %zu: %s\n", k + 1, plans[k].empty() ? "none" : Joined(plans[k], " -> ").c_str());
    for (const ExecutedMove& m : moves) {
      if (m.plan != static_cast<int>(k)) continue;
      t += "    " + m.object + (m.held ? ": held" : ": refused (" + m.reason + ")");
      if (!m.deviations.empty()) t += "; " + Joined(m.deviations, "; ") + " -> plan again";
      t += "\n";
    }
  }
  return t;
}

}  // namespace qtree::api
