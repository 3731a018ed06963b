// What people look at beside the JSON: the main job's report page, the search's pictures
// (Graphviz), the bench's plots (matplotlib).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "api/internal.h"
#include "api/plan_support.h"
#include "api/render.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "oracle/physics_oracle.h"
#include "scene/mjcf_composer.h"

namespace qtree::api {

namespace fs = std::filesystem;
using oracle::PhysicsOracle;

void CheckTreeOutput(const std::string& path) {
  if (path.empty()) return;
  CheckOutputFolder(path);
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".svg" && ext != ".png" && ext != ".dot") {
    throw InputError({InputProblem{path, 0, 0, "--tree: expected a .svg, .png or .dot file"}});
  }
  if (ext != ".dot" && FindProgram("dot").empty()) {
    throw InputError({InputProblem{path, 0, 0, "--tree: needs Graphviz's dot (tools/setup installs graphviz)"}});
  }
}

void WriteTreePicture(const std::string& dot, const std::string& path) {
  if (fs::path(path).extension() == ".dot") {
    WriteText(path, dot);
    return;
  }
  const std::string ext = fs::path(path).extension().string().substr(1);
  const std::string source = path + ".dot.tmp." + std::to_string(::getpid());
  WriteText(source, dot);
  WriteAtomically(path, [&](const std::string& tmp) {
    const int rc = RunProgram({FindProgram("dot"), "-T" + ext, "-o", tmp, source});
    if (rc != 0) throw InputError({InputProblem{path, 0, 0, "Graphviz's dot failed (exit " + std::to_string(rc) + ")"}});
  }, "." + ext);
  std::error_code ec;
  fs::remove(source, ec);
}

std::string Plotter() {
  // Debian's, where python3-matplotlib lives, before any other on PATH
  for (const std::string& python : {std::string("/usr/bin/python3"), FindProgram("python3")}) {
    if (!python.empty() && ::access(python.c_str(), X_OK) == 0 &&
        RunProgram({python, "-c", "import matplotlib"}) == 0) {
      return python;
    }
  }
  return "";
}

void PlotBench(const std::string& csv_text, const std::string& png, const std::string& title) {
  const std::string csv_path = png + ".csv.tmp." + std::to_string(::getpid());
  WriteText(csv_path, csv_text);
  const std::string script = (fs::path(scene::DataDir()) / "tools" / "plot_bench.py").string();
  const int rc = RunProgram({Plotter(), script, csv_path, png, "--title", title});
  std::error_code ec;
  fs::remove(csv_path, ec);
  if (rc != 0) throw InputError({InputProblem{png, 0, 0, "the plot could not be drawn (plot_bench.py exit " + std::to_string(rc) + ")"}});
}

namespace {

// Text made safe inside HTML.
std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The report's timing: planning, the motion layer's calls by outcome, the drawing.
std::string ReportTiming(const RunResult& r, const PhysicsOracle& oracle) {
  std::map<std::string, std::pair<int, double>> by;
  for (const PhysicsOracle::CallRecord& c : oracle.calls()) {
    by[c.OutcomeName()].first += 1;
    by[c.OutcomeName()].second += c.seconds;
  }
  std::string h = "<h2>Timing</h2>\n<table><tr><th>stage</th><th>calls</th><th>wall time [s]</th><th>per call [s]</th></tr>\n";
  h += Format("<tr><td>planning (search and proof)</td><td>%d</td><td>%.2f</td><td></td></tr>\n",
              r.plan.kinematic_calls + r.plan.physics_calls, r.plan.seconds);
  for (const auto& [name, n] : by) {
    h += Format("<tr><td>physics oracle: %s</td><td>%d</td><td>%.2f</td><td>%.3f</td></tr>\n", Html(name).c_str(),
                n.first, n.second, n.second / std::max(1, n.first));
  }
  const std::string drawing =
      r.render.drawn_ahead > 0 ? Format("%d frames, %d of them drawn while physics verified the plan", r.render.frames,
                                        r.render.drawn_ahead)
                               : Format("%d frames, %.0f frames/s", r.render.frames,
                                        r.render.frames / std::max(1e-9, r.render.seconds));
  h += Format("<tr><td>drawing after planning (%s)</td><td></td><td>%.2f</td><td></td></tr>\n</table>\n",
              Html(drawing).c_str(), r.render.seconds);
  return h;
}

// The refusals the search met: what was refused after what, why, and what would open it.
std::string ReportRefused(const PlanResult& p) {
  if (p.refused.empty()) return "";
  std::string h = "<h2>Refused moves</h2>\n<table><tr><th>object</th><th>after</th><th>reason</th><th>blocked until relocated</th></tr>\n";
  const size_t shown = std::min<size_t>(p.refused.size(), 200);
  for (size_t i = 0; i < shown; ++i) {
    const PlanResult::Refusal& x = p.refused[i];
    std::vector<std::string> sets;
    for (const auto& set : x.blockers) sets.push_back(Html(Joined(set, " + ")));
    h += "<tr><td>" + Html(x.object) + "</td><td>" + Html(x.prefix.empty() ? "(start)" : Joined(x.prefix, ", ")) +
         "</td><td>" + Html(x.reason) + "</td><td>" + (sets.empty() ? "nothing helps" : Joined(sets, " or ")) +
         "</td></tr>\n";
  }
  h += "</table>\n";
  if (shown < p.refused.size()) h += Format("<p>and %zu more in the plan JSON.</p>\n", p.refused.size() - shown);
  return h;
}

// The report page of a main job: static, no script, no server; the pictures beside it.
// Each move's margins in physics: every quantity the verdict read against its limit, the one
// that came closest to turning it in bold.
std::string ReportMargins(const PlanResult& p) {
  if (std::none_of(p.steps.begin(), p.steps.end(), [](const PlanStep& s) { return !s.margins.empty(); })) return "";
  std::vector<std::string> names;
  for (const PlanStep& s : p.steps) {
    for (const MarginFigure& m : s.margins) {
      if (std::find(names.begin(), names.end(), m.name) == names.end()) names.push_back(m.name);
    }
  }
  std::string h = "<h2>Margins</h2>\n<p>Each move in physics: the value the verdict read, its limit (&ge; a lower "
                  "bound), the closest to its limit in bold.</p>\n<table><tr><th>move</th>";
  for (const std::string& n : names) h += "<th>" + Html(n) + "</th>";
  h += "</tr>\n";
  for (const PlanStep& s : p.steps) {
    const MarginFigure* closest = nullptr;
    for (const MarginFigure& m : s.margins) {
      if (m.name.rfind("solver_", 0) != 0 && (closest == nullptr || m.headroom < closest->headroom)) closest = &m;
    }
    h += "<tr><td>" + Html(s.object) + (s.adjudicated ? " (judged at the reference)" : "") + "</td>";
    for (const std::string& n : names) {
      const auto m = std::find_if(s.margins.begin(), s.margins.end(), [&](const MarginFigure& x) { return x.name == n; });
      if (m == s.margins.end()) {
        h += "<td></td>";
        continue;
      }
      const std::string cell = Format("%g / %s%g", m->value, m->at_least ? "&ge;" : "", m->limit);
      h += "<td>" + (&*m == closest ? "<b>" + cell + "</b>" : cell) + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

// Each move's k / K: the perturbed worlds (the scene's `uncertainty:`) that reached it and, of
// them, those where it held; what refused it in the others.
std::string ReportRobust(const PlanResult& p) {
  if (p.robust_worlds == 0) return "";
  std::string h = Format("<h2>Robustness</h2>\n<p>The plan executed again in %d perturbed world%s (%s): "
                         "friction, masses, poses and contacts drawn from the scene's uncertainty. It held in %d.</p>\n"
                         "<table><tr><th>move</th><th>held / reached</th><th>refused in</th></tr>\n",
                         p.robust_worlds, p.robust_worlds == 1 ? "" : "s", p.WorldSeeds().c_str(), p.robust_plan_held);
  for (const PlanStep& s : p.steps) {
    h += Format("<tr><td>%s</td><td>%d / %d</td><td>%s</td></tr>\n", Html(s.object).c_str(), s.robust_held,
                s.robust_worlds, Html(Joined(s.robust_failures, "; ")).c_str());
  }
  return h + "</table>\n";
}

}  // namespace

std::string ReportPage(const RunResult& r, const PhysicsOracle& oracle) {
  const PlanResult& p = r.plan;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>qtree: " + Html(r.check.scene) +
                  "</title>\n<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}"
                  "img{max-width:100%;border:1px solid #ccc}table{border-collapse:collapse}"
                  "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}th{background:#eee}"
                  "code{background:#f4f4f4}</style></head><body>\n";
  h += "<h1>" + Html(r.check.scene) + "</h1>\n<p>Scene <code>" + Html(r.check.file) + "</code>: " +
       std::to_string(r.check.obstacles) + " obstacles, " + std::to_string(r.check.fixtures) + " fixtures, target <b>" +
       Html(r.check.target) + "</b>.</p>\n";
  std::vector<std::string> names;
  for (const std::string& n : p.sequence) names.push_back(Html(n));
  h += "<h2>Plan</h2>\n<p><b>" + Joined(names, " &rarr; ") + "</b></p>\n<ul>";
  h += "<li>certificate: " + std::string(p.certificate.proven ? "proven optimal (" + Html(p.certificate.method) + ")" : "not proven") +
       (p.certificate.assumptions.empty() ? "" : ", assuming " + Html(Joined(p.certificate.assumptions, ", "))) + "</li>";
  h += "<li>lower bound: level " + std::to_string(p.certificate.lower_bound) + "</li>";
  h += Format("<li>%d kinematic calls, %d physics calls (%zu refused, %d audit) in %.1f s</li>", p.kinematic_calls,
              p.physics_calls, p.physics_refusals.size(), p.physics_audit_calls, p.seconds);
  for (const std::string& v : p.certificate.violations) h += "<li>assumption broken: " + Html(v) + "</li>";
  h += "</ul>\n<p><a href=\"plan_result.json\">plan JSON</a> &middot; <a href=\"plan.json\">render summary</a></p>\n";
  h += "<h2>Keyframes</h2>\n<img src=\"keyframes.png\" alt=\"keyframes\">\n";
  h += "<h2>Overview</h2>\n<img src=\"overview.png\" alt=\"overview\">\n";
  if (r.tree_drawn) h += "<h2>The search</h2>\n<img src=\"tree.svg\" alt=\"search tree\">\n";
  if (!r.render.video.empty()) h += "<h2>Video</h2>\n<video src=\"plan.mp4\" controls></video>\n";
  h += "<h2>Motion-layer calls</h2>\n<table><tr><th>#</th><th>outcome</th><th>wall time [s]</th><th>slip [mm]</th>"
       "<th>turn in hand [deg]</th><th>placed tilt [deg]</th></tr>\n";
  int k = 0;
  for (const PhysicsOracle::CallRecord& c : oracle.calls()) {
    h += Format("<tr><td>%d</td><td>%s</td><td>%.3f</td>", ++k, c.OutcomeName().c_str(), c.seconds);
    h += c.grip.measured ? Format("<td>%.1f</td><td>%.1f</td><td>%.1f</td></tr>\n", 1e3 * c.grip.slip, c.grip.tilt_deg,
                                  c.grip.placed_tilt_deg)
                         : std::string("<td></td><td></td><td></td></tr>\n");
  }
  h += "</table>\n";
  h += ReportMargins(p) + ReportRobust(p) + ReportTiming(r, oracle) + ReportRefused(p);
  h += "<p>Play it in the viewer: <code>qtree view " + Html(r.check.file) + " --plan " +
       Html((fs::path(r.out_dir) / "plan_result.json").string()) + "</code></p>\n";
  return h + "</body></html>\n";
}

}  // namespace qtree::api
