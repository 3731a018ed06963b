// Where the arm relocates a lone cylinder: a grid of radii and bearings around the base on a
// table that surrounds the arm, each cell one relocation (physics on unless --no-physics) to a
// free slot 60 deg away at the same radius, the target parked behind the arm. Prints the grid
// (stdout) and the feasible share overall and on each side.
// Usage: qtree_bench_workspace [--no-physics] [--why] [--wide] [--arm jaco2|panda]
//   --why: each refusal's reason on stderr; --wide: radii 0.45 to 1.00 m (where the band ends)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "motion/relocator.h"
#include "motion/workspace_scene.h"
#include "scene/arm_description.h"
#include "scene/scene_spec.h"
#include "sim/world.h"

namespace {

using qtree::motion::Relocation;
using qtree::motion::RelocationOptions;
using qtree::motion::Relocator;
using qtree::motion::Stage;
using qtree::scene::SceneSpec;

constexpr double kDeg = M_PI / 180.0;

// One letter per cell: "o" relocated; "p" refused in planning, "c" by the STPIK check, "x" in physics.
char Letter(const Relocation& r) {
  if (r.feasible) return 'o';
  return r.refused_at == Stage::kPlanning ? 'p' : r.refused_at == Stage::kCheck ? 'c' : 'x';
}

}  // namespace

int main(int argc, char** argv) {
  bool physics = true, why = false, wide = false;
  std::shared_ptr<const qtree::scene::ArmDescription> arm;  // null: the Jaco2
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--arm") == 0 && i + 1 < argc) {
      const std::string file = qtree::scene::BundledArmFile(argv[++i]);
      if (file.empty()) {
        std::fprintf(stderr, "--arm: expected %s\n", qtree::scene::BundledArmNames().c_str());
        return 2;
      }
      arm = qtree::scene::LoadArmDescriptionShared(file);
      continue;
    }
    physics = physics && std::strcmp(argv[i], "--no-physics") != 0;
    why = why || std::strcmp(argv[i], "--why") == 0;
    wide = wide || std::strcmp(argv[i], "--wide") == 0;
  }
  RelocationOptions options;
  options.physics = physics;
  std::vector<double> radii, bearings;
  for (int k = wide ? -2 : 0; k <= (wide ? 9 : 7); ++k) radii.push_back(0.55 + 0.05 * k);
  for (int k = -5; k <= 5; ++k) bearings.push_back(30.0 * k);
  const auto start = std::chrono::steady_clock::now();
  int feasible = 0, cells = 0, left = 0, right = 0, left_cells = 0, right_cells = 0;
  double slip = 0.0, turn = 0.0, placed = 0.0;
  std::printf("%s, lone 6 cm cylinder, %s; o relocated, p refused in planning, c by the STPIK check, x in physics\n",
              arm ? arm->name.c_str() : "jaco2", physics ? "physics on" : "planning and STPIK check only");
  std::printf("r (m) \\ bearing (deg)");
  for (double b : bearings) std::printf(" %5.0f", b);
  std::printf("\n");
  for (double r : radii) {
    std::printf("%20.2f ", r);
    for (double b : bearings) {
      SceneSpec s = qtree::testing::WorkspaceCell(r, b * kDeg);
      s.arm = arm;
      qtree::sim::World world(s);
      const Relocation rel = Relocator(s, options).Relocate(world, "C", qtree::motion::FreeDestinations(world, s, "C"));
      std::printf(" %5c", Letter(rel));
      if (why && !rel.feasible) std::fprintf(stderr, "r %.2f bearing %4.0f: %s\n", r, b, rel.detail.c_str());
      std::fflush(stdout);
      ++cells;
      feasible += rel.feasible;
      if (b > 0) ++left_cells, left += rel.feasible;
      if (b < 0) ++right_cells, right += rel.feasible;
      if (rel.feasible && rel.grip.measured) {
        slip = std::max(slip, rel.grip.slip);
        turn = std::max(turn, rel.grip.tilt_deg);
        placed = std::max(placed, rel.grip.placed_tilt_deg);
      }
    }
    std::printf("\n");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("feasible %d of %d cells (%.0f %%); left (bearing > 0) %d of %d (%.0f %%), right %d of %d (%.0f %%)\n",
              feasible, cells, 100.0 * feasible / cells, left, left_cells, 100.0 * left / left_cells, right,
              right_cells, 100.0 * right / right_cells);
  if (physics && feasible > 0) {
    std::printf("held by friction: at most %.1f mm slip and %.1f deg turn in the hand, placed %.1f deg from upright\n",
                1e3 * slip, turn, placed);
  }
  std::printf("%.1f s\n", seconds);
  return 0;
}
