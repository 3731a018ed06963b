// Reading an arm's description.
#include "scene/arm_description.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <utility>

#include "common/error.h"
#include "common/yaml_reader.h"
#include "scene/mjcf_composer.h"

namespace qtree::scene {

namespace fs = std::filesystem;

namespace {

// A list of names under `key` (at least one, each a nonempty scalar), the key marked as read;
// records problems.
std::vector<std::string> Names(MapReader& r, const std::string& key) {
  std::vector<std::string> out;
  const YAML::Node list = r.Child(key, true);
  if (!list.IsDefined()) return out;
  if (!list.IsSequence() || list.size() == 0) {
    r.Problem(key, "expected a list of names");
    return out;
  }
  for (const YAML::Node& item : list) {
    if (!item.IsScalar() || item.Scalar().empty() || item.Scalar().size() > 128) {
      r.Problem(key, "expected a name at each place of the list");
      return {};
    }
    out.push_back(item.Scalar());
  }
  return out;
}

// A list of numbers under `key` (absent: empty), the key marked as read; records problems.
std::vector<double> NumberList(MapReader& r, const std::string& key) {
  std::vector<double> out;
  const YAML::Node list = r.Child(key, true);
  if (!list.IsDefined()) return out;
  if (!list.IsSequence()) {
    r.Problem(key, "expected a list of numbers");
    return out;
  }
  for (const YAML::Node& item : list) {
    double x = 0.0;
    try {
      x = item.as<double>();
    } catch (const YAML::Exception&) {
      r.Problem(key, "expected a list of numbers");
      return {};
    }
    out.push_back(x);
  }
  return out;
}

// The hand's drives and the widths they hold (`fingers:`), into *d.
void ReadFingers(MapReader& r, ArmDescription* d, ProblemList* problems) {
  const YAML::Node hand = r.Child("fingers", true);
  if (!hand.IsDefined()) return;
  if (!hand.IsMap()) {
    r.ProblemAt(hand, "fingers: expected a map (actuators, body_prefix, close, min_width, max_width)");
  } else {
    MapReader f(hand, "fingers", problems);
    for (const auto& entry : hand) {
      if (entry.first.IsScalar()) d->lines["fingers." + entry.first.Scalar()] = entry.first.Mark().line + 1;
    }
    d->finger_actuators = Names(f, "actuators");
    d->finger_prefix = f.String("body_prefix");
    d->finger_close = f.Number("close");
    if (f.Has("close") && !(d->finger_close > 0.0)) f.Problem("close", "expected the drives' closed target, above 0 (open)");
    d->finger_hold_stiffness = f.Number("hold_stiffness", 0.0, true);
    if (!(d->finger_hold_stiffness >= 0.0)) f.Problem("hold_stiffness", "expected a stiffness of at least 0 (0: plain servos)");
    d->finger_hold_first = f.String("hold_first", "", true);
    if (f.Has("hold_first") && d->finger_hold_first.rfind(d->finger_prefix, 0) != 0) {
      f.Problem("hold_first", "expected a finger body (starting with the fingers' body_prefix)");
    }
    d->min_width = f.Number("min_width");
    d->max_width = f.Number("max_width");
    if (f.Has("min_width") && f.Has("max_width") && !(d->min_width > 0.0 && d->min_width < d->max_width && d->max_width <= 0.5)) {
      f.Problem("max_width", "expected 0 < min_width < max_width <= 0.5 m");
    }
    f.Finish();
  }
}

// The planner's volume of the hand and wrist when stated (`planner_hand:`), into *d.
void ReadPlannerHand(MapReader& r, ArmDescription* d, ProblemList* problems) {
  const YAML::Node node = r.Child("planner_hand", false);
  if (!node.IsDefined()) return;
  if (!node.IsMap()) {
    r.ProblemAt(node, "planner_hand: expected a map (radius, front, grasp_reach, back, wrist_radius, wrist_back; m)");
    return;
  }
  MapReader h(node, "planner_hand", problems);
  for (const auto& entry : node) {
    if (entry.first.IsScalar()) d->lines["planner_hand." + entry.first.Scalar()] = entry.first.Mark().line + 1;
  }
  ArmDescription::PlannerHandFigures& f = d->planner_hand;
  f.stated = true;
  const std::pair<const char*, double*> keys[] = {{"radius", &f.radius}, {"front", &f.front},
                                                  {"grasp_reach", &f.grasp_reach}, {"back", &f.back},
                                                  {"wrist_radius", &f.wrist_radius}, {"wrist_back", &f.wrist_back}};
  for (const auto& [key, value] : keys) {
    *value = h.Number(key);
    if (h.Has(key) && !(std::abs(*value) <= 1.0)) h.Problem(key, "expected a length within 1 m of the tool centre");
  }
  if (h.Has("radius") && !(f.radius > 0.0)) h.Problem("radius", "expected a radius above 0 m");
  if (h.Has("wrist_radius") && !(f.wrist_radius > 0.0)) h.Problem("wrist_radius", "expected a radius above 0 m");
  if (h.Has("back") && h.Has("wrist_back") && !(f.back >= 0.0 && f.wrist_back >= f.back)) {
    h.Problem("wrist_back", "expected 0 <= back <= wrist_back (m behind the tool centre)");
  }
  h.Finish();
}

}  // namespace

int ArmDescription::LineOf(const std::string& key) const {
  auto it = lines.find(key);
  return it == lines.end() ? 0 : it->second;
}

std::string ArmDescription::Key() const {
  std::string k = "arm " + name + " hand " + hand + " prefix " + body_prefix + " tool " + tool_site + " home " + home_key +
                  " fingers " + finger_prefix;
  for (const auto* list : {&joints, &actuators, &links, &finger_actuators}) {
    for (const std::string& x : *list) k += " " + x;
  }
  char number[96];
  for (double x : max_speed) k += (std::snprintf(number, sizeof number, " %.17g", x), number);
  k += (std::snprintf(number, sizeof number, " %.17g", min_width), number);
  k += (std::snprintf(number, sizeof number, " %.17g", max_width), number);
  k += (std::snprintf(number, sizeof number, " reach %.17g %.17g", reach_min, reach_max), number);
  k += (std::snprintf(number, sizeof number, " heading %.17g", approach_heading), number);
  k += (std::snprintf(number, sizeof number, " close %.17g hold %.17g ", finger_close, finger_hold_stiffness), number);
  k += finger_hold_first;
  if (planner_hand.stated) {
    const PlannerHandFigures& h = planner_hand;
    for (double x : {h.radius, h.front, h.grasp_reach, h.back, h.wrist_radius, h.wrist_back}) {
      k += (std::snprintf(number, sizeof number, " %.17g", x), number);
    }
  }
  return k;
}

bool ArmDescription::IsArmBody(const std::string& body) const {
  return body.rfind(body_prefix, 0) == 0 || body.rfind(finger_prefix, 0) == 0;
}

ArmDescription LoadArmDescription(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  ProblemList problems(path);
  if (!root.IsMap()) {
    problems.Add(root.Mark().line, root.Mark().column, "expected a map: an arm's description (mjcf/README.md)");
    problems.ThrowIfAny();
  }
  ArmDescription d;
  d.file = path;
  for (const auto& entry : root) {
    if (entry.first.IsScalar()) d.lines[entry.first.Scalar()] = entry.first.Mark().line + 1;
  }
  MapReader r(root, "arm", &problems);
  d.name = r.String("name");
  if (r.Has("name") && !IsValidName(d.name)) r.Problem("name", std::string("expected ") + kNameRule);
  const std::string mjcf = r.String("mjcf");
  if (!mjcf.empty()) {
    std::error_code ec;
    const fs::path p = fs::path(path).parent_path() / mjcf;
    if (!fs::is_regular_file(p, ec)) {
      r.Problem("mjcf", "no file '" + mjcf.substr(0, 128) + "' beside the description (expected the arm's MJCF)");
    } else {
      d.mjcf = fs::absolute(p, ec).lexically_normal().string();
    }
  }
  d.joints = Names(r, "joints");
  d.actuators = Names(r, "actuators");
  d.links = Names(r, "links");
  const size_t n = d.joints.size();
  if (n != 0 && n != 6 && n != 7) r.Problem("joints", "expected 6 or 7 joints, got " + std::to_string(n));
  if (!d.actuators.empty() && d.actuators.size() != n) {
    r.Problem("actuators", "expected one per joint (" + std::to_string(n) + "), got " + std::to_string(d.actuators.size()));
  }
  if (!d.links.empty() && d.links.size() != n) {
    r.Problem("links", "expected one per joint (" + std::to_string(n) + "), got " + std::to_string(d.links.size()));
  }
  d.hand = r.String("hand");
  d.body_prefix = r.String("body_prefix");
  d.tool_site = r.String("tool_site");
  d.home_key = r.String("home_key", "home", true);
  // the published joint speeds, in deg/s or rad/s as published
  const bool in_deg = r.Has("max_speed_deg");
  const std::string speed_key = in_deg ? "max_speed_deg" : "max_speed";
  if (in_deg && r.Has("max_speed")) r.Problem("max_speed", "give max_speed (rad/s) or max_speed_deg (deg/s), not both");
  if (!in_deg && !r.Has("max_speed")) r.Problem("max_speed", "missing: expected each joint's published speed (rad/s; or max_speed_deg in deg/s)");
  const std::vector<double> speeds = r.Has(speed_key) ? NumberList(r, speed_key) : std::vector<double>();
  if (r.Has(speed_key) && speeds.size() != n) {
    r.Problem(speed_key, "expected one speed per joint (" + std::to_string(n) + "), got " + std::to_string(speeds.size()));
  }
  const double top = in_deg ? 1000.0 : 1000.0 * M_PI / 180.0;
  for (double s : speeds) {
    if (!(s > 0.0 && s <= top)) {
      r.Problem(speed_key, in_deg ? "expected speeds in (0, 1000] deg/s" : "expected speeds in (0, 17.45] rad/s");
      break;
    }
  }
  for (double s : speeds) d.max_speed.push_back(in_deg ? s * M_PI / 180.0 : s);
  const std::vector<double> reach = r.Numbers("reach", 2);
  if (r.Has("reach")) {
    d.reach_min = reach[0];
    d.reach_max = reach[1];
    if (!(reach[0] > 0.0 && reach[0] < reach[1] && reach[1] <= 3.0)) {
      r.Problem("reach", "expected [min, max] with 0 < min < max <= 3 m (the side-grasp band from the base axis)");
    }
  }
  const double heading_deg = r.Number("approach_heading_deg", 0.0, true);
  if (!(std::abs(heading_deg) <= 90.0)) r.Problem("approach_heading_deg", "expected -90 to 90 deg off the bearing");
  d.approach_heading = heading_deg * M_PI / 180.0;
  ReadFingers(r, &d, &problems);
  ReadPlannerHand(r, &d, &problems);
  r.Finish();
  problems.ThrowIfAny();
  return d;
}

std::shared_ptr<const ArmDescription> LoadArmDescriptionShared(const std::string& path) {
  return std::make_shared<const ArmDescription>(LoadArmDescription(path));
}

namespace {
// The bundled arms: name, description file under mjcf/.
constexpr std::pair<const char*, const char*> kBundledArms[] = {{"jaco2", "j2s7s300.yaml"}, {"panda", "panda.yaml"}};
}  // namespace

std::string BundledArmFile(const std::string& name) {
  for (const auto& [arm, file] : kBundledArms) {
    if (name == arm) return (fs::path(DataDir()) / "mjcf" / file).string();
  }
  return "";
}

std::string BundledArmNames() {
  std::string names;
  for (size_t k = 0; k < std::size(kBundledArms); ++k) {
    names += (k == 0 ? "" : k + 1 == std::size(kBundledArms) ? " or " : ", ") + std::string(kBundledArms[k].first);
  }
  return names;
}

std::shared_ptr<const ArmDescription> BundledArmShared() {
  static const std::shared_ptr<const ArmDescription> arm = LoadArmDescriptionShared(BundledArmFile("jaco2"));
  return arm;
}

const ArmDescription& BundledArm() { return *BundledArmShared(); }

}  // namespace qtree::scene
