// Arms.
#include "api/arm.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "control/arm_reach.h"
#include "scene/arm_description.h"
#include "scene/mjcf_composer.h"
#include "sim/arm_kinematics.h"
#include "sim/world.h"

namespace qtree::api {

ArmReport CheckArm(const std::string& description) {
  const std::shared_ptr<const scene::ArmDescription> arm = scene::LoadArmDescriptionShared(description);
  ArmReport r = sim::CheckArmModel(*arm);
  // the side-grasp band, mapped on the arm alone (its base on a table at its own height), the
  // hand as at home
  sim::World world(scene::ComposedModel{ReadFile(arm->mjcf), {}, {}, arm});
  world.ResetHome();
  sim::ArmKinematics kin(world);
  r.reach = control::MapSideGraspBand(kin, control::kSideGraspHeights, control::kSideGraspHeadings);
  // the reach must lie in the band of the approach the arm takes (the mapped heading nearest its
  // approach_heading_deg: the radial band unless it states another)
  double heading = 0.0;
  for (double h : control::kSideGraspHeadings) {
    if (std::abs(h - arm->approach_heading) < std::abs(heading - arm->approach_heading)) heading = h;
  }
  double lo = -1e9, hi = 1e9;
  for (const sim::ReachBand::Row& row : r.reach.rows) {
    if (row.heading != heading) continue;
    lo = std::max(lo, row.lo);
    hi = std::min(hi, row.hi);
  }
  if (arm->reach_min < lo - 1e-9 || arm->reach_max > hi + 1e-9) {
    const std::string approach =
        heading == 0.0 ? std::string("") : Format(" approaching %+.0f deg off the bearing", heading * 180.0 / M_PI);
    std::string message =
        lo <= hi ? Format("reach: expected within the band measured%s, %.2f .. %.2f m", approach.c_str(), lo, hi)
                 : "reach: the arm reaches no level side grasp" + approach + " at every height";
    // each height's walk at that heading: how far it went and why it stopped
    for (const sim::ReachBand::Row& row : r.reach.rows) {
      if (row.heading != heading) continue;
      message += row.lo <= row.hi ? Format("; %.2f m up: %.2f .. %.2f m (beyond: %s; nearer: %s)", row.height, row.lo, row.hi,
                                           row.stop_out.empty() ? "the walk's end" : row.stop_out.c_str(),
                                           row.stop_in.empty() ? "the walk's end" : row.stop_in.c_str())
                                  : Format("; %.2f m up: %s", row.height, row.stop_out.c_str());
    }
    throw InputError({InputProblem{arm->file, arm->LineOf("reach"), 0, message}});
  }
  return r;
}

namespace {

// The heading whose band is widest at every height (the narrowest height's width): the radial
// one when it is 0.2 m wide.
void BestHeading(ArmHomeCandidate* c) {
  c->best_width = -1.0;
  for (double heading : control::kSideGraspHeadings) {
    double lo = -1e9, hi = 1e9;
    for (const sim::ReachBand::Row& row : c->band.rows) {
      if (row.heading != heading) continue;
      lo = std::max(lo, row.lo);
      hi = std::min(hi, row.hi);
    }
    // the radial approach unless its band is under 0.2 m wide and another's is wider
    if (hi - lo > c->best_width && (c->best_width < 0.2 || heading == 0.0)) {
      c->best_width = hi - lo;
      c->best_heading_deg = heading * 180.0 / M_PI;
      c->best_lo = lo;
      c->best_hi = hi;
    }
  }
}

}  // namespace

ArmHomeReport FindArmHome(const std::string& description, const ArmHomeOptions& options) {
  if (options.tries < 1 || options.candidates < 1 || !(options.out > 0.0) || !(options.up > 0.0)) {
    throw InputError({InputProblem{description, 0, 0,
                                   "arm home: expected --tries and --candidates of at least 1, --out and --up above 0"}});
  }
  const std::shared_ptr<const scene::ArmDescription> arm = scene::LoadArmDescriptionShared(description);
  sim::CheckArmModel(*arm);
  ArmHomeReport r;
  r.description = description;
  r.name = arm->name;
  r.options = options;
  sim::World world(scene::ComposedModel{ReadFile(arm->mjcf), {}, {}, arm});
  world.ResetHome();
  sim::ArmKinematics kin(world);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<control::LevelHome> homes =
      control::FindLevelHomes(kin, options.out, options.up, options.seed, options.tries, 12, &r.level);
  std::fprintf(stderr, "arm home: %d of %d starts reached a level pose clear of the arm and the table; the best %zu "
               "tried with approaches (%.1f s)\n", r.level, options.tries, homes.size(), elapsed());
  if (homes.size() > static_cast<size_t>(options.candidates)) homes.resize(static_cast<size_t>(options.candidates));
  for (size_t i = 0; i < homes.size(); ++i) {
    ArmHomeCandidate c;
    c.q.assign(homes[i].q.data(), homes[i].q.data() + kin.dof());
    c.heading_deg = homes[i].heading * 180.0 / M_PI;
    c.margin = homes[i].margin;
    c.lines_tracked = homes[i].lines_tracked;
    c.lines_tried = static_cast<int>(control::kHomeTrialHeights.size() * control::kHomeTrialBearings.size() *
                                     control::kHomeTrialDistances.size());
    kin.SetHome(homes[i].q);
    c.band = control::MapSideGraspBand(kin, control::kSideGraspHeights, control::kSideGraspHeadings);
    BestHeading(&c);
    c.keyframe = sim::KeyframeXml(world, c.q, arm->home_key);
    std::fprintf(stderr, "arm home: candidate %zu of %zu mapped (%.1f s)\n", i + 1, homes.size(), elapsed());
    r.candidates.push_back(std::move(c));
  }
  std::stable_sort(r.candidates.begin(), r.candidates.end(),
                   [](const ArmHomeCandidate& a, const ArmHomeCandidate& b) {
                     return a.lines_tracked != b.lines_tracked ? a.lines_tracked > b.lines_tracked
                                                               : a.best_width > b.best_width;
                   });
  return r;
}

std::string ArmHomeReport::ToText() const {
  std::string t = Format("arm %s (%s): %d of %d starts reached the tool level %.2f m out, %.2f m up (seed %llu)\n",
                         name.c_str(), description.c_str(), level, options.tries, options.out, options.up,
                         static_cast<unsigned long long>(options.seed));
  if (candidates.empty()) {
    return t + "  no level home found: the tool cannot be level there clear of the arm and the table; try "
               "another --out or --up, more --tries, or check the tool site's axes (z the approach)\n";
  }
  for (size_t i = 0; i < candidates.size(); ++i) {
    const ArmHomeCandidate& c = candidates[i];
    std::string q;
    for (double v : c.q) q += Format(q.empty() ? "%.4f" : " %.4f", v);
    t += Format("%s (%s): %.0f %% of each joint's range left, approach %+.0f deg off the bearing; %d of %d trial "
                "approaches tracked\n",
                i == 0 ? "best" : "also", q.c_str(), c.margin * 100.0, c.heading_deg, c.lines_tracked, c.lines_tried);
    t += c.best_width >= 0.0 ? Format("  side grasps from it: %.2f .. %.2f m at every height, approaching %+.0f deg off the bearing\n",
                                      c.best_lo, c.best_hi, c.best_heading_deg)
                             : std::string("  side grasps from it: none at every height\n");
    t += c.band.RowsText();
    if (i == 0) t += "  paste into the MJCF's <keyframe>:\n    " + c.keyframe + "\n";
  }
  const ArmHomeCandidate& b = candidates.front();
  if (b.band.lo <= b.band.hi) {
    t += Format("  and into the description: reach: [%.2f, %.2f] (the radial band, 3 cm kept off each end)", 
                std::ceil((b.band.lo + 0.03) * 100.0 - 1e-6) / 100.0, std::floor((b.band.hi - 0.03) * 100.0 + 1e-6) / 100.0);
    if (b.best_heading_deg != 0.0) t += Format(", approach_heading_deg: %.0f", b.best_heading_deg);
    t += "\n";
  }
  return t;
}

std::string ArmHomeReport::ToJson() const {
  nlohmann::ordered_json j;
  j["description"] = description;
  j["name"] = name;
  j["out"] = options.out;
  j["up"] = options.up;
  j["seed"] = options.seed;
  j["tries"] = options.tries;
  j["level"] = level;
  j["candidates"] = nlohmann::ordered_json::array();
  for (const ArmHomeCandidate& c : candidates) {
    j["candidates"].push_back({{"q", c.q}, {"heading_deg", c.heading_deg}, {"margin", c.margin},
                               {"trials_tracked", {c.lines_tracked, c.lines_tried}},
                               {"best_heading_deg", c.best_heading_deg}, {"best_band", {c.best_lo, c.best_hi}},
                               {"side_grasp_band", c.band.ToJson()}, {"keyframe", c.keyframe}});
  }
  return j.dump(2);
}

}  // namespace qtree::api
