// Checking an arm's description against its MJCF.
#include "sim/arm_check.h"

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "common/error.h"
#include "common/format.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::sim {

namespace {

// Whether `body` is `ancestor` or hangs below it.
bool Below(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return body == ancestor;
}

// The narrowest object a bundled scene holds (a 45.1 mm box): a hand that cannot open to it takes
// none of them from the side.
constexpr double kNarrowestBundledObject = 0.0451;

// The hand as the tool site sees it at home: the site between the fingers, its x their closing
// line (each slide finger moves along it), its z pointing out past them; and wide enough.
template <class Problem>
void CheckHandAtHome(const mjModel* m, const mjData* d, const scene::ArmDescription& arm, int site, Problem&& problem) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
  const Eigen::Vector3d p(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  bool left = false, right = false, behind = true;
  std::string across;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    if (body == nullptr || std::string(body).rfind(arm.finger_prefix, 0) != 0) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const Eigen::Vector3d local = R.transpose() * (Eigen::Vector3d(d->geom_xpos + 3 * g) - p);
    left = left || local.x() > 0.002;
    right = right || local.x() < -0.002;
  }
  for (int j = 0; j < m->njnt; ++j) {
    const char* body = mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[j]);
    if (body == nullptr || std::string(body).rfind(arm.finger_prefix, 0) != 0) continue;
    const Eigen::Vector3d origin = R.transpose() * (Eigen::Vector3d(d->xpos + 3 * m->jnt_bodyid[j]) - p);
    behind = behind && origin.z() < 0.0;
    if (m->jnt_type[j] != mjJNT_SLIDE) continue;
    const Eigen::Vector3d axis = R.transpose() * Eigen::Vector3d(d->xaxis + 3 * j);
    if (std::abs(axis.x()) < 0.9 && across.empty()) {
      across = Format("'%s' slides along (%.2f, %.2f, %.2f) in the site's frame", mj_id2name(m, mjOBJ_JOINT, j),
                      axis.x(), axis.y(), axis.z());
    }
  }
  if (!left || !right) problem("tool_site", "'" + arm.tool_site + "' is not between the fingers (their collision geoms all lie on one side of its x)");
  if (!across.empty()) problem("tool_site", "'" + arm.tool_site + "''s x is not the fingers' closing line: " + across);
  if (!behind) problem("tool_site", "'" + arm.tool_site + "''s z does not point out past the fingers (a finger hangs ahead of it)");
  if (arm.max_width < kNarrowestBundledObject) {
    problem("fingers.max_width", Format("the hand holds at most %.1f mm: narrower than every object qtree's scenes hold (the narrowest, "
                              "a %.1f mm box)", arm.max_width * 1e3, kNarrowestBundledObject * 1e3));
  }
}

// Joint k of the description checked in the model (its type, range, link, place in the chain
// below *previous, capsules, drive), with its figures; nullopt when it is not a hinge or slide
// of the model. *previous becomes its body.
template <class Problem>
std::optional<ArmJointFigures> CheckJoint(const mjModel* m, const scene::ArmDescription& arm, size_t k, int* previous,
                                          const Problem& problem) {
  const std::string& name = arm.joints[k];
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (j < 0) {
    problem("joints", "no joint '" + name + "' in the MJCF");
    return std::nullopt;
  }
  ArmJointFigures f;
  f.name = name;
  const int type = m->jnt_type[j];
  if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
    problem("joints", "'" + name + "' is not a hinge or a slide");
    return std::nullopt;
  }
  f.type = type == mjJNT_HINGE ? "hinge" : "slide";
  if (!m->jnt_limited[j]) problem("joints", "'" + name + "' has no range in the MJCF (qtree needs its limits)");
  f.lo = m->jnt_range[2 * j];
  f.hi = m->jnt_range[2 * j + 1];
  f.max_speed = k < arm.max_speed.size() ? arm.max_speed[k] : 0.0;
  const int body = m->jnt_bodyid[j];
  if (k < arm.links.size()) {
    const int link = mj_name2id(m, mjOBJ_BODY, arm.links[k].c_str());
    if (link < 0) {
      problem("links", "no body '" + arm.links[k] + "' in the MJCF");
    } else if (link != body) {
      problem("links", "'" + name + "' turns body '" + std::string(mj_id2name(m, mjOBJ_BODY, body)) + "', not '" +
                           arm.links[k] + "'");
    }
    if (arm.links[k].rfind(arm.body_prefix, 0) != 0) {
      problem("body_prefix", "link '" + arm.links[k] + "' does not start with '" + arm.body_prefix + "'");
    }
  }
  if (*previous >= 0 && !Below(m, body, *previous)) {
    problem("joints", "'" + name + "' does not hang below '" + arm.joints[k - 1] + "': not the chain's order");
  }
  *previous = body;
  for (int g = 0; g < m->ngeom; ++g) {
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    const bool round = m->geom_type[g] == mjGEOM_CAPSULE || m->geom_type[g] == mjGEOM_CYLINDER;
    if (collides && round && m->geom_bodyid[g] == body) ++f.capsules;
  }
  if (f.capsules == 0) problem("links", "'" + name + "''s body has no collision capsule: the STPIK would not see it");
  if (k < arm.actuators.size()) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, arm.actuators[k].c_str());
    if (a < 0) {
      problem("actuators", "no actuator '" + arm.actuators[k] + "' in the MJCF");
    } else if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      problem("actuators", "'" + arm.actuators[k] + "' does not drive '" + name + "'");
    }
    const double damping = m->dof_damping[m->jnt_dofadr[j]];
    if (a >= 0 && m->actuator_forcelimited[a] && damping > 0.0) {
      f.held_speed = std::max(std::abs(m->actuator_forcerange[2 * a]), std::abs(m->actuator_forcerange[2 * a + 1])) / damping;
    }
  }
  return f;
}

}  // namespace

ArmCheckReport CheckArmModel(const scene::ArmDescription& arm) {
  std::vector<InputProblem> problems;
  auto problem = [&](const std::string& key, const std::string& message) {
    problems.push_back(InputProblem{arm.file, arm.LineOf(key), 0, key + ": " + message});
  };
  const MujocoHooks hooks;
  char error[1024] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(mj_loadXML(arm.mjcf.c_str(), nullptr, error, sizeof error),
                                                     mj_deleteModel);
  if (!model) {
    problem("mjcf", std::string("MuJoCo cannot compile it: ") + error);
    throw InputError(problems);
  }
  const mjModel* m = model.get();
  ArmCheckReport r;
  r.description = arm.file;
  r.name = arm.name;
  r.mjcf = arm.mjcf;
  r.min_width = arm.min_width;
  r.max_width = arm.max_width;
  r.stated_reach = {arm.reach_min, arm.reach_max};
  const int hand = mj_name2id(m, mjOBJ_BODY, arm.hand.c_str());
  if (hand < 0) problem("hand", "no body '" + arm.hand + "' in the MJCF");
  int previous = -1;
  for (size_t k = 0; k < arm.joints.size(); ++k) {
    if (std::optional<ArmJointFigures> f = CheckJoint(m, arm, k, &previous, problem)) r.joints.push_back(*f);
  }
  if (hand >= 0 && previous >= 0 && !Below(m, hand, previous)) {
    problem("hand", "'" + arm.hand + "' does not hang below the last joint");
  }
  const int site = mj_name2id(m, mjOBJ_SITE, arm.tool_site.c_str());
  if (site < 0) {
    problem("tool_site", "no site '" + arm.tool_site + "' in the MJCF");
  } else if (hand >= 0 && !Below(m, m->site_bodyid[site], hand)) {
    problem("tool_site", "'" + arm.tool_site + "' is not on the hand '" + arm.hand + "'");
  }
  for (const std::string& name : arm.finger_actuators) {
    if (mj_name2id(m, mjOBJ_ACTUATOR, name.c_str()) < 0) problem("fingers", "no actuator '" + name + "' in the MJCF");
  }
  bool fingers = false;
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name != nullptr && std::string(name).rfind(arm.finger_prefix, 0) == 0) fingers = fingers || (hand >= 0 && Below(m, b, hand));
  }
  if (!fingers) problem("fingers", "no body starting with '" + arm.finger_prefix + "' on the hand");
  const int key = mj_name2id(m, mjOBJ_KEY, arm.home_key.c_str());
  if (key < 0) problem("home_key", "no keyframe '" + arm.home_key + "' in the MJCF");
  if (!problems.empty()) throw InputError(problems);
  // the tool at home
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  if (!data) throw SimError("cannot allocate mjData for the arm's check");
  mju_copy(data->qpos, m->key_qpos + key * m->nq, m->nq);
  mj_kinematics(m, data.get());
  for (int i = 0; i < 3; ++i) r.tool_at_home[i] = data->site_xpos[3 * site + i];
  const int first = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, arm.joints.front().c_str())];
  const double* base = data->xpos + 3 * first;
  r.tool_reach_at_home = std::hypot(r.tool_at_home[0] - base[0], r.tool_at_home[1] - base[1]);
  CheckHandAtHome(m, data.get(), arm, site, problem);
  r.planner_hand = arm.planner_hand;
  r.hand_parts = HandPartsAtHome(m, data.get(), arm);
  if (!problems.empty()) throw InputError(problems);
  return r;
}

std::string ArmCheckReport::ToText() const {
  std::string t = Format("arm %s (%s): %zu joints, model %s\n", name.c_str(), description.c_str(), joints.size(),
                         mjcf.c_str());
  for (const ArmJointFigures& j : joints) {
    const bool hinge = j.type == "hinge";
    const double unit = hinge ? 180.0 / M_PI : 1.0;
    t += Format("  %-12s %s %8.1f .. %6.1f %s, %5.1f %s/s, %d collision capsule%s", j.name.c_str(), j.type.c_str(),
                j.lo * unit, j.hi * unit, hinge ? "deg" : "m", j.max_speed * unit, hinge ? "deg" : "m",
                j.capsules, j.capsules == 1 ? "" : "s");
    // a drive whose force the joint's damping takes before the published speed: the simulated
    // joint lags the STPIK when it moves faster
    if (j.held_speed > 0.0 && j.held_speed < j.max_speed) {
      t += Format("; its drive holds %.0f %% of that speed against the joint's damping", 100.0 * j.held_speed / j.max_speed);
    }
    t += "\n";
  }
  t += Format("  tool at home (%.3f, %.3f, %.3f) m, %.3f m out from the first joint; grips %.0f to %.0f mm\n",
              tool_at_home[0], tool_at_home[1], tool_at_home[2], tool_reach_at_home, min_width * 1e3, max_width * 1e3);
  t += PlannerHandText();
  if (reach.rows.empty()) return t;
  t += reach.lo <= reach.hi ? Format("  side grasps (tool level, radial approach) from %.2f to %.2f m out at every height",
                                     reach.lo, reach.hi)
                            : std::string("  no level side grasp at every height");
  t += Format("; the description holds scenes to %.2f .. %.2f m\n", stated_reach[0], stated_reach[1]);
  return t + reach.RowsText();
}

std::string ArmCheckReport::PlannerHandText() const {
  const scene::ArmDescription::PlannerHandFigures& h = planner_hand;
  if (h.stated) {
    return Format("  the planner's hand (stated): %.0f mm about the approach from %.0f mm ahead of the tool to %.0f mm "
                  "behind (%.0f mm ahead at the object), the wrist %.0f mm out to %.0f mm behind\n",
                  h.radius * 1e3, h.front * 1e3, h.back * 1e3, h.grasp_reach * 1e3, h.wrist_radius * 1e3,
                  h.wrist_back * 1e3);
  }
  double ahead = 0.0, behind = 0.0, side = 0.0, below = 0.0;
  int fingers = 0;
  for (const HandPart& p : hand_parts) {
    for (const std::array<double, 3>& x : {p.a, p.b}) {
      ahead = std::max(ahead, x[0] + p.radius);
      behind = std::max(behind, p.radius - x[0]);
      side = std::max(side, std::abs(x[1]) + p.radius);
      below = std::max(below, p.radius - x[2]);
    }
    fingers += p.finger ? 1 : 0;
  }
  return Format("  the planner's hand: its %zu collision capsules at home (%d of the open fingers), %.0f mm ahead of the "
                "tool to %.0f mm behind, %.0f mm to either side, %.0f mm below\n",
                hand_parts.size(), fingers, ahead * 1e3, behind * 1e3, side * 1e3, below * 1e3);
}

std::string ReachBand::RowsText() const {
  std::string t;
  double height = -1.0;
  for (const Row& row : rows) {
    if (row.height != height) t += Format("    %.2f m up:", row.height);
    height = row.height;
    t += row.lo <= row.hi ? Format("  %+4.0f deg %.2f .. %.2f", row.heading * 180.0 / M_PI, row.lo, row.hi)
                          : Format("  %+4.0f deg none", row.heading * 180.0 / M_PI);
    if (&row == &rows.back() || (&row + 1)->height != height) t += " m\n";
  }
  return t;
}

nlohmann::ordered_json ReachBand::ToJson() const {
  nlohmann::ordered_json band;
  band["measured"] = {lo, hi};
  band["rows"] = nlohmann::ordered_json::array();
  for (const Row& row : rows) {
    band["rows"].push_back({{"height", row.height}, {"heading_deg", row.heading * 180.0 / M_PI}, {"lo", row.lo},
                            {"hi", row.hi}, {"stop_out", row.stop_out}, {"stop_in", row.stop_in}});
  }
  return band;
}

std::string ArmCheckReport::ToJson() const {
  nlohmann::ordered_json j;
  j["description"] = description;
  j["name"] = name;
  j["mjcf"] = mjcf;
  j["joints"] = nlohmann::ordered_json::array();
  for (const ArmJointFigures& f : joints) {
    j["joints"].push_back({{"name", f.name}, {"type", f.type}, {"range", {f.lo, f.hi}}, {"max_speed", f.max_speed},
                           {"held_speed", f.held_speed},
                           {"capsules", f.capsules}});
  }
  j["tool_at_home"] = tool_at_home;
  nlohmann::ordered_json hand;
  hand["stated"] = planner_hand.stated;
  if (planner_hand.stated) {
    const scene::ArmDescription::PlannerHandFigures& h = planner_hand;
    hand.update({{"radius", h.radius}, {"front", h.front}, {"grasp_reach", h.grasp_reach}, {"back", h.back},
                 {"wrist_radius", h.wrist_radius}, {"wrist_back", h.wrist_back}});
  } else {
    hand["parts"] = nlohmann::ordered_json::array();
    for (const HandPart& p : hand_parts) {
      hand["parts"].push_back({{"name", p.name}, {"a", p.a}, {"b", p.b}, {"radius", p.radius}, {"finger", p.finger}});
    }
  }
  j["planner_hand"] = hand;
  j["tool_reach_at_home"] = tool_reach_at_home;
  j["grip_widths"] = {min_width, max_width};
  j["reach"] = {stated_reach[0], stated_reach[1]};
  j["side_grasp_band"] = reach.ToJson();
  return j.dump(2);
}

std::string KeyframeXml(const World& world, const std::vector<double>& q, const std::string& name) {
  const mjModel* m = world.model();
  std::vector<double> qpos(static_cast<size_t>(m->nq), 0.0);
  for (size_t k = 0; k < q.size() && k < world.arm_qpos().size(); ++k) qpos[world.arm_qpos()[k]] = q[k];
  std::string line = "<key name=\"" + name + "\" qpos=\"";
  for (int i = 0; i < m->nq; ++i) line += Format(i ? " %.4f" : "%.4f", qpos[i] == 0.0 ? 0.0 : qpos[i]);
  line += "\" ctrl=\"";
  for (int a = 0; a < m->nu; ++a) {
    const int joint = m->actuator_trntype[a] == mjTRN_JOINT ? m->actuator_trnid[2 * a] : -1;
    const double target = joint >= 0 ? qpos[m->jnt_qposadr[joint]] : 0.0;
    line += Format(a ? " %.4f" : "%.4f", target == 0.0 ? 0.0 : target);
  }
  return line + "\"/>";
}

}  // namespace qtree::sim
