// Tests for scene_loader.
#include "scene/scene_loader.h"
#include "scene/mesh_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <regex>

#include "common/error.h"
#include "common/format.h"
#include "test_util.h"

namespace qtree::scene {
namespace {

using qtree::testing::DataPath;
using qtree::testing::TempDir;
using qtree::testing::WriteFile;

// A valid scene; tests replace one line to make it bad. Line numbers are noted at the right.
const char* kGood = R"(name: small
table:
  size: [1.1, 1.6]
  center: [0.45, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: T
  shape: cylinder
  radius: 0.03
  height: 0.12
  position: [0.76, 0.0]
  place: [0.5, -0.45]
obstacles:
  - {name: A, shape: cylinder, radius: 0.03, height: 0.12, position: [0.66, 0.0]}
  - {name: B, shape: box, size: [0.05, 0.05, 0.12], position: [0.74, 0.12]}
relocation_zone:
  slots: [[0.4, 0.55], [0.5, 0.45]]
)";

// Replaces the text `from` by `to` in the good scene, writes it, and returns the error.
InputError LoadBad(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = WriteFile(TempDir("bad") + "/bad.yaml", text);
  try {
    LoadScene(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "scene was accepted: " << to;
  return InputError("none");
}

// Whether some problem is on `line` and its message matches `pattern`.
bool HasProblem(const InputError& e, int line, const std::string& pattern) {
  for (const InputProblem& p : e.problems()) {
    if (p.line == line && std::regex_search(p.message, std::regex(pattern))) return true;
  }
  return false;
}

TEST(SceneLoader, LoadsAGoodScene) {
  const std::string path = WriteFile(TempDir("good") + "/good.yaml", kGood);
  const SceneSpec s = LoadScene(path);
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.target.name, "T");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].shape, Shape::kBox);
  EXPECT_DOUBLE_EQ(s.obstacles[1].height, 0.12);
  EXPECT_EQ(s.obstacles[1].line, 17);
  EXPECT_EQ(s.zone.slots.size(), 2u);
  EXPECT_DOUBLE_EQ(s.target_place[1], -0.45);
}

// The relocation zone's placement: first_come by default, keep_ways when asked; another word is
// refused on its line.
TEST(SceneLoader, ReadsThePlacementOfTheRelocationZone) {
  EXPECT_FALSE(LoadScene(WriteFile(TempDir("first") + "/s.yaml", kGood)).zone.keep_ways);
  std::string text = kGood;
  text += "  placement: keep_ways\n";
  EXPECT_TRUE(LoadScene(WriteFile(TempDir("keep") + "/s.yaml", text)).zone.keep_ways);
  const InputError e = LoadBad("  slots: [[0.4, 0.55], [0.5, 0.45]]", "  slots: [[0.4, 0.55]]\n  placement: nearest");
  EXPECT_TRUE(HasProblem(e, 20, "placement.*expected first_come or keep_ways")) << e.what();
}

TEST(SceneLoader, LoadsTheBundledScenarios) {
  for (const char* name : {"scenario1", "scenario2", "scenario3", "mesh_test"}) {
    const SceneSpec s = LoadScene(DataPath(std::string("scenes/") + name + ".yaml"));
    EXPECT_EQ(s.name, name);
  }
  EXPECT_EQ(LoadScene(DataPath("scenes/scenario1.yaml")).obstacles.size(), 5u);
  EXPECT_EQ(LoadScene(DataPath("scenes/scenario2.yaml")).obstacles.size(), 10u);
  EXPECT_EQ(LoadScene(DataPath("scenes/scenario3.yaml")).obstacles.size(), 15u);
}

TEST(SceneLoader, MeshObjectsGetABoundingCylinder) {
  const SceneSpec s = LoadScene(DataPath("scenes/mesh_test.yaml"));
  EXPECT_EQ(s.target.shape, Shape::kMesh);
  EXPECT_NEAR(s.target.radius, 0.032, 0.001);  // bottle body radius
  EXPECT_NEAR(s.target.height, 0.2, 1e-4);
  EXPECT_GT(s.target.mesh_stl.size(), 84u);    // binary STL header and count, then triangles
  const ObjectSpec* mug = s.Find("mug");
  ASSERT_NE(mug, nullptr);
  EXPECT_NEAR(mug->radius, 0.04, 0.001);
}

// The household set in assets/ (tools/make_meshes.py): each loads, the can written as a scan
// (an open, noisy STL soup with non-manifold edges) gets the can's bound within a millimetre,
// and the handle widens the mug's.
TEST(SceneLoader, TheBundledHouseholdMeshesLoad) {
  auto bound = [](const std::string& asset) {
    const std::string text =
        "table: {size: [1.1, 1.8], center: [0.45, 0.0], height: 0.7}\nrobot: {base: [0.0, 0.0]}\n"
        "target: {name: cup, shape: cylinder, radius: 0.03, height: 0.12, position: [0.80, 0.0], place: [0.58, -0.42]}\n"
        "obstacles:\n  - {name: thing, shape: mesh, mesh: " + DataPath("assets/" + asset) +
        ", position: [0.66, 0.30]}\nrelocation_zone:\n  slots: [[0.36, 0.62]]\n";
    const SceneSpec s = LoadSceneText(text, asset + ".yaml", ".");
    return std::make_pair(s.Find("thing")->radius, s.Find("thing")->height);
  };
  const auto can = bound("can.obj"), scan = bound("scan_can.stl");
  EXPECT_NEAR(can.first, 0.033, 0.001);
  EXPECT_NEAR(can.second, 0.12, 0.001);
  EXPECT_NEAR(scan.first, can.first, 0.001);
  EXPECT_NEAR(scan.second, can.second, 0.001);
  const auto box = bound("cereal_box.obj");
  EXPECT_NEAR(box.first, 0.5 * std::hypot(0.04, 0.09), 0.002);  // the footprint's circle
  EXPECT_NEAR(box.second, 0.14, 0.001);
  EXPECT_GT(bound("mug_handle.obj").first, bound("mug.obj").first + 0.01);
}

// The scene's uncertainty (the ranges perturbed worlds are drawn from): read, and each bad key
// refused at its line.
TEST(SceneLoader, ReadsTheUncertaintyAndRefusesItsBadKeysAtTheirLines) {
  std::string text = kGood;
  text += "uncertainty:\n  friction: [0.8, 1.2]\n  position_mm: 1.5\n";
  const SceneSpec s = LoadScene(WriteFile(TempDir("unc") + "/s.yaml", text));
  EXPECT_TRUE(s.uncertainty.given);
  EXPECT_EQ(s.uncertainty.friction, (std::array<double, 2>{0.8, 1.2}));
  EXPECT_DOUBLE_EQ(s.uncertainty.position, 0.0015);
  EXPECT_EQ(s.uncertainty.mass, (std::array<double, 2>{0.8, 1.2}));  // the default
  const std::string slots = "  slots: [[0.4, 0.55], [0.5, 0.45]]";
  const InputError unknown = LoadBad(slots, slots + "\nuncertainty:\n  friction: [0.8, 1.2]\n  fricton: 2");
  EXPECT_TRUE(HasProblem(unknown, 22, "unknown key 'fricton'")) << unknown.what();
  const InputError factor = LoadBad(slots, slots + "\nuncertainty:\n  friction: [1.2, 1.4]");
  EXPECT_TRUE(HasProblem(factor, 21, "uncertainty.friction.*0 < lo <= 1 <= hi")) << factor.what();
  const InputError pair = LoadBad(slots, slots + "\nuncertainty:\n  mass: [0.9]");
  EXPECT_TRUE(HasProblem(pair, 21, "mass")) << pair.what();
  const InputError negative = LoadBad(slots, slots + "\nuncertainty:\n  yaw_deg: -1");
  EXPECT_TRUE(HasProblem(negative, 21, "uncertainty.yaw_deg.*\\[0, 30\\]")) << negative.what();
  const InputError contact = LoadBad(slots, slots + "\nphysics:\n  contact_time_scale: 3");
  EXPECT_TRUE(HasProblem(contact, 21, "contact_time_scale")) << contact.what();
}

TEST(SceneLoader, RefusesYamlSyntaxWithItsLine) {
  InputError e = LoadBad("  height: 0.7\n", "  height: [0.7\n");
  ASSERT_EQ(e.problems().size(), 1u);
  EXPECT_NE(e.problems()[0].message.find("YAML syntax"), std::string::npos);
  EXPECT_GT(e.problems()[0].line, 0);
}

TEST(SceneLoader, RefusesUnknownAndMissingKeys) {
  InputError unknown = LoadBad("  height: 0.7\n", "  height: 0.7\n  colour: red\n");
  EXPECT_TRUE(HasProblem(unknown, 6, "unknown key 'colour'"));
  InputError missing = LoadBad("  position: [0.76, 0.0]\n", "");
  EXPECT_TRUE(HasProblem(missing, 9, "target.position: missing"));
}

TEST(SceneLoader, RefusesWrongTypesAndNonFiniteNumbers) {
  EXPECT_TRUE(HasProblem(LoadBad("height: 0.7", "height: tall"), 5, "expected a number"));
  EXPECT_TRUE(HasProblem(LoadBad("radius: 0.03\n  height", "radius: .nan\n  height"), 11,
                         "finite"));
  EXPECT_TRUE(HasProblem(LoadBad("size: [1.1, 1.6]", "size: [1.1]"), 3, "list of 2 numbers"));
}

TEST(SceneLoader, RefusesNonPositiveSizesAndOutOfRangeNumbers) {
  EXPECT_TRUE(HasProblem(LoadBad("size: [0.05, 0.05, 0.12]", "size: [0.05, -0.05, 0.12]"), 17,
                         "positive"));
  EXPECT_TRUE(HasProblem(LoadBad("radius: 0.03\n  height", "radius: 0\n  height"), 11,
                         "positive"));
  EXPECT_TRUE(HasProblem(LoadBad("height: 0.7", "height: 7"), 5, "expected a value in"));
}

// Sizes and masses outside what a hand takes and MuJoCo simulates stably are refused with
// their line (a height of 1e308 used to reach the simulation and hang it).
TEST(SceneLoader, RefusesSizesAndMassesBeyondWhatCanBeSimulated) {
  EXPECT_TRUE(HasProblem(LoadBad("radius: 0.03\n  height", "radius: 1e-9\n  height"), 11, "expected a value in"));
  EXPECT_TRUE(HasProblem(LoadBad("radius: 0.03\n  height: 0.12", "radius: 0.03\n  height: 1e308"), 12,
                         "expected a value in"));
  EXPECT_TRUE(HasProblem(LoadBad("size: [0.05, 0.05, 0.12]", "size: [0.05, 5, 0.12]"), 17, "0.01 to 1 m"));
}

TEST(SceneLoader, RefusesDuplicateNames) {
  EXPECT_TRUE(HasProblem(LoadBad("{name: B,", "{name: A,"), 17, "duplicate object name 'A'"));
}

TEST(SceneLoader, RefusesOverlapsOffTableAndOutOfReach) {
  EXPECT_TRUE(HasProblem(LoadBad("position: [0.66, 0.0]", "position: [0.72, 0.0]"), 16,
                         "overlap"));
  EXPECT_TRUE(HasProblem(LoadBad("position: [0.74, 0.12]", "position: [0.6, 0.79]"), 17,
                         "off the table"));
  EXPECT_TRUE(HasProblem(LoadBad("position: [0.74, 0.12]", "position: [0.4, 0.12]"), 17,
                         "arm's side-grasp reach"));
}

// Fixtures: planned around and simulated, never relocated; they may stand anywhere on the table
// (no reach band), but not on an object, a slot or the target's place.
TEST(SceneLoader, ReadsFixturesAndChecksTheirPlaces) {
  const std::string wall = "relocation_zone:";
  const std::string with =
      "fixtures:\n  - {name: wall, shape: box, size: [0.05, 0.3, 0.2], position: [0.25, -0.3]}\n"
      "relocation_zone:";  // 19
  std::string text = kGood;
  text.replace(text.find(wall), wall.size(), with);
  const SceneSpec s = LoadScene(WriteFile(TempDir("fixture") + "/fixture.yaml", text));
  ASSERT_EQ(s.fixtures.size(), 1u);
  EXPECT_TRUE(s.fixtures[0].is_fixture);
  EXPECT_FALSE(s.obstacles[0].is_fixture);
  EXPECT_EQ(s.fixtures[0].line, 19);
  EXPECT_DOUBLE_EQ(s.fixtures[0].mass, 2.0);  // heavy unless told
  EXPECT_EQ(s.Objects().size(), 4u);
  EXPECT_EQ(s.Find("wall"), &s.fixtures[0]);
  // 0.39 m from the base: out of the grasp band, which a fixture does not need
  EXPECT_NEAR(std::hypot(s.fixtures[0].xy[0], s.fixtures[0].xy[1]), 0.39, 0.001);

  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures:\n  - {name: A, shape: box, size: [0.05, 0.3, 0.2], position: [0.25, -0.3]}\n" + wall),
                         19, "duplicate object name 'A'"));
  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures:\n  - {name: W, shape: box, size: [0.05, 0.3, 0.2], position: [0.66, 0.05]}\n" + wall),
                         19, "objects 'A' and 'W' overlap"));
  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures:\n  - {name: W, shape: box, size: [0.1, 0.1, 0.2], position: [0.5, -0.45]}\n" + wall),
                         14, "p_t,f collides with fixture 'W'"));
  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures:\n  - {name: W, shape: box, size: [0.1, 0.1, 0.2], position: [0.4, 0.55]}\n" + wall),
                         21, "relocation slot 1 overlaps object 'W'"));
  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures: []\n" + wall), 18, "fixtures: expected a non-empty list"));
  EXPECT_TRUE(HasProblem(LoadBad(wall, "fixtures:\n  - {name: W, shape: box, size: [0.1, 0.1, 0.2], position: [0.25, -0.3], grip: 1}\n" + wall),
                         19, "grip"));
}

TEST(SceneLoader, RefusesAnEmptyZoneAndBadSlotsWithTheirLines) {
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]", "slots: []"), 19, "no slots"));
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]",
                                 "slots:\n    - [0.4, 0.55]\n    - [0.1, 0.2]"),
                         21, "relocation slot 2 is out of the arm's reach"));
}

// Counts are bounded before any work: a list of 3000 obstacles, 20 000 slots or a region whose
// grid would hold 12 million slots used to hang the loader or the simulation.
TEST(SceneLoader, RefusesCountsBeyondWhatATableHolds) {
  std::string many = "obstacles:\n";
  for (int i = 0; i < 59; ++i) {
    many += "  - {name: X" + std::to_string(i) + ", shape: cylinder, radius: 0.03, height: 0.12, position: [0.66, 0.0]}\n";
  }
  EXPECT_TRUE(HasProblem(LoadBad("obstacles:\n", many), 16, "61 objects; expected at most 60"));
  std::string slots = "slots:\n";
  for (int i = 0; i < 401; ++i) slots += "    - [0.4, 0.55]\n";
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]\n", slots), 20, "401 slots; expected at most 400"));
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]",
                                 "region: {min: [0.0, 0.5], max: [0.4, 0.8], pitch: 0.0001}"),
                         19, "pitch: expected a value in \\[0.01, 1\\]"));
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]",
                                 "region: {min: [-5, -5], max: [5, 5], pitch: 0.01}"),
                         19, "makes 1002001 slots; expected at most 400"));
  EXPECT_TRUE(HasProblem(LoadBad("slots: [[0.4, 0.55], [0.5, 0.45]]",
                                 "region: {min: [-1e300, 0], max: [0.4, 0.8], pitch: 0.1}"),
                         19, "within 10 m"));
}

TEST(SceneLoader, RefusesAnEmptyDocumentOnItsFirstLine) {
  const std::string path = WriteFile(TempDir("empty_scene") + "/empty.yaml", "");
  try {
    LoadScene(path);
    ADD_FAILURE() << "an empty scene was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].line, 1);
    EXPECT_NE(e.problems()[0].message.find("expected a map of keys"), std::string::npos);
  }
}

TEST(SceneLoader, RefusesACollidingFinalPlace) {
  EXPECT_TRUE(HasProblem(LoadBad("place: [0.5, -0.45]", "place: [0.66, 0.02]"), 14,
                         "p_t,f collides with obstacle 'A'"));
}

TEST(SceneLoader, ListsEveryProblemAtOnce) {
  std::string text = kGood;
  text.replace(text.find("height: 0.7"), 11, "height: tall");
  text.replace(text.find("{name: B,"), 9, "{name: A,");
  text.replace(text.find("robot:"), 6, "robots:");
  const std::string path = WriteFile(TempDir("many") + "/many.yaml", text);
  try {
    LoadScene(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_GE(e.problems().size(), 3u);
    EXPECT_TRUE(HasProblem(e, 5, "expected a number"));
    EXPECT_TRUE(HasProblem(e, 17, "duplicate"));
    EXPECT_TRUE(HasProblem(e, 6, "unknown key 'robots'"));
    // every message names the file, line and column
    EXPECT_NE(std::string(e.what()).find(path + ":5:"), std::string::npos) << e.what();
  }
}

// An open scan (a tetrahedron without its base) loads: the physics uses its hull.
TEST(SceneLoader, TakesAnOpenMeshByItsHull) {
  const std::string dir = TempDir("openmesh");
  WriteFile(dir + "/open.obj", "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nf 1 2 3\nf 1 2 4\nf 1 3 4\n");
  std::string text = kGood;
  text.replace(text.find("shape: cylinder\n  radius: 0.03\n  height: 0.12"),
               std::string("shape: cylinder\n  radius: 0.03\n  height: 0.12").size(),
               "shape: mesh\n  mesh: open.obj");
  const SceneSpec s = LoadScene(WriteFile(dir + "/scene.yaml", text));
  EXPECT_EQ(s.target.shape, Shape::kMesh);
  EXPECT_NEAR(s.target.height, 0.05, 1e-6);
  ImportedMesh mesh;
  std::string error;
  ASSERT_TRUE(ImportMesh(dir + "/open.obj", 1.0, UpAxis::kZ, &mesh, &error)) << error;
  EXPECT_EQ(mesh.open_edges, 3);
  EXPECT_EQ(mesh.hull_triangles, 4);
  EXPECT_NEAR(mesh.volume, 0.05 * 0.05 * 0.05 / 6.0, 1e-10);
}

// The vertices of a box of 6 x 4 x 10 cm as (x, y, z), and its 12 triangles wound outward.
const std::vector<std::array<double, 3>> kBox = {{0, 0, 0}, {0.06, 0, 0}, {0.06, 0.04, 0}, {0, 0.04, 0},
                                                 {0, 0, 0.1}, {0.06, 0, 0.1}, {0.06, 0.04, 0.1}, {0, 0.04, 0.1}};
const std::vector<std::array<int, 3>> kBoxFaces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                                   {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

// The box as an indexed OBJ, its coordinates times `k`, mapped by `axes` (file x, y, z from box axes).
std::string BoxObj(double k = 1.0, std::array<int, 3> axes = {0, 1, 2}) {
  std::string t;
  for (const auto& v : kBox) t += Format("v %.9g %.9g %.9g\n", k * v[axes[0]], k * v[axes[1]], k * v[axes[2]]);
  for (const auto& f : kBoxFaces) t += Format("f %d %d %d\n", f[0] + 1, f[1] + 1, f[2] + 1);
  return t;
}

// The same box as a binary STL triangle soup: every triangle its own three vertices and a normal.
std::string BoxStl() {
  std::string out(80, ' ');
  const uint32_t n = static_cast<uint32_t>(kBoxFaces.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : kBoxFaces) {
    const float zero[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(zero), 12);
    for (int k : f) {
      const float v[3] = {static_cast<float>(kBox[k][0]), static_cast<float>(kBox[k][1]), static_cast<float>(kBox[k][2])};
      out.append(reinterpret_cast<const char*>(v), 12);
    }
    out.append(2, '\0');
  }
  return out;
}

// A mesh stands on the hull face it rests on: the box turned 3 deg about x in its file is turned
// back (its own footprint and height); upright, it is not turned; turned 30 deg, no face it can
// rest on is within the 20 deg levelled, and it is taken as the file has it.
TEST(MeshImport, AMeshIsStoodOnTheHullFaceItRestsOn) {
  const std::string dir = TempDir("tilted");
  ImportedMesh upright, tilted, far;
  std::string error;
  ASSERT_TRUE(ImportMesh(WriteFile(dir + "/upright.obj", BoxObj()), 1.0, UpAxis::kZ, &upright, &error)) << error;
  EXPECT_EQ(upright.levelled_deg, 0.0);
  ASSERT_TRUE(ImportMesh(WriteFile(dir + "/tilted.obj", qtree::testing::TiltedBoxObj(3.0 * M_PI / 180.0)), 1.0, UpAxis::kZ, &tilted,
                         &error))
      << error;
  EXPECT_NEAR(tilted.levelled_deg, 3.0, 1e-4);  // the file's floats
  EXPECT_NEAR(tilted.size_x, 0.06, 1e-6);
  EXPECT_NEAR(tilted.size_y, 0.04, 1e-6);
  EXPECT_NEAR(tilted.height, 0.1, 1e-6);
  EXPECT_NEAR(tilted.volume, upright.volume, 1e-10);
  ASSERT_TRUE(ImportMesh(WriteFile(dir + "/far.obj", qtree::testing::TiltedBoxObj(30.0 * M_PI / 180.0)), 1.0, UpAxis::kZ, &far, &error))
      << error;
  EXPECT_EQ(far.levelled_deg, 0.0);
  EXPECT_NEAR(far.height, 0.04 * std::sin(M_PI / 6) + 0.1 * std::cos(M_PI / 6), 1e-6);
}

TEST(MeshImport, ATriangleSoupStlAndAnIndexedObjOfOneSolidGiveTheSameHull) {
  const std::string dir = TempDir("soup");
  const std::string obj = WriteFile(dir + "/box.obj", BoxObj());
  const std::string stl = WriteFile(dir + "/box.stl", BoxStl());
  ImportedMesh a, b;
  std::string error;
  ASSERT_TRUE(ImportMesh(obj, 1.0, UpAxis::kZ, &a, &error)) << error;
  ASSERT_TRUE(ImportMesh(stl, 1.0, UpAxis::kZ, &b, &error)) << error;
  EXPECT_EQ(b.vertices, 8);  // welded by position although the soup repeats every corner
  EXPECT_EQ(a.open_edges + a.nonmanifold_edges + b.open_edges + b.nonmanifold_edges, 0);
  EXPECT_EQ(a.hull_vertices, 8);
  EXPECT_EQ(b.hull_vertices, 8);
  EXPECT_NEAR(a.volume, 0.06 * 0.04 * 0.1, 1e-9);
  EXPECT_NEAR(b.volume, a.volume, 1e-9);
  EXPECT_NEAR(b.size_x, 0.06, 1e-6);
  EXPECT_NEAR(b.size_y, 0.04, 1e-6);
  EXPECT_NEAR(b.height, 0.1, 1e-6);
  EXPECT_NEAR(a.radius, b.radius, 1e-7);
}

TEST(MeshImport, AnInsideOutAndANonManifoldMeshAreTakenByTheirHull) {
  const std::string dir = TempDir("insideout");
  const std::string vertices = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n";
  const std::string outward = WriteFile(dir + "/out.obj", vertices + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string inward = WriteFile(dir + "/in.obj", vertices + "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
  ImportedMesh a, b;
  std::string error;
  ASSERT_TRUE(ImportMesh(outward, 1.0, UpAxis::kZ, &a, &error)) << error;
  ASSERT_TRUE(ImportMesh(inward, 1.0, UpAxis::kZ, &b, &error)) << error;
  EXPECT_EQ(a.stl, b.stl);  // the same solid, wound outward either way
  // two tetrahedra sharing an edge: four triangles on it
  const std::string bowtie = WriteFile(dir + "/bowtie.obj",
                                       vertices + "v 0.05 -0.1 0.05\nv -0.1 0.05 0.05\n"
                                                  "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 2 5\nf 1 5 6\nf 1 6 2\nf 2 6 5\n");
  ImportedMesh c;
  ASSERT_TRUE(ImportMesh(bowtie, 1.0, UpAxis::kZ, &c, &error)) << error;
  EXPECT_GE(c.nonmanifold_edges, 1);
  EXPECT_GT(c.volume, a.volume);
}

TEST(MeshImport, RefusesAFlatMeshAndHintsAtMillimetres) {
  const std::string dir = TempDir("badmesh");
  ImportedMesh m;
  std::string error;
  const std::string flat = WriteFile(dir + "/flat.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n");
  EXPECT_FALSE(ImportMesh(flat, 1.0, UpAxis::kZ, &m, &error));
  EXPECT_NE(error.find("spans no solid"), std::string::npos) << error;
  const std::string mm = WriteFile(dir + "/mm.obj", BoxObj(1000.0));
  EXPECT_FALSE(ImportMesh(mm, 1.0, UpAxis::kZ, &m, &error));
  EXPECT_NE(error.find("looks like millimetres: scale: 0.001?"), std::string::npos) << error;
  ASSERT_TRUE(ImportMesh(mm, 0.001, UpAxis::kZ, &m, &error)) << error;
  EXPECT_NEAR(m.height, 0.1, 1e-6);
  const std::string two = WriteFile(dir + "/two.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n");
  EXPECT_FALSE(ImportMesh(two, 1.0, UpAxis::kZ, &m, &error));
}

// A binary STL whose one vertex is not a number (found by the mesh fuzzer: it passed the extents
// and crashed qhull) is refused with a sentence naming the vertex.
TEST(MeshImport, RefusesAVertexThatIsNotANumber) {
  const std::string dir = TempDir("nanmesh");
  std::string stl = BoxStl();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&stl[80 + 4 + 12 + 4], &nan, 4);  // the first triangle's first vertex, its y
  ImportedMesh m;
  std::string error;
  EXPECT_FALSE(ImportMesh(WriteFile(dir + "/nan.stl", stl), 1.0, UpAxis::kZ, &m, &error));
  EXPECT_NE(error.find("has a coordinate that is not a finite number"), std::string::npos) << error;
}

TEST(MeshImport, AFileWithYUpStandsOnZ) {
  const std::string dir = TempDir("yup");
  // the box's height (10 cm) along the file's y
  const std::string yup = WriteFile(dir + "/yup.obj", BoxObj(1.0, {0, 2, 1}));
  ImportedMesh m;
  std::string error;
  ASSERT_TRUE(ImportMesh(yup, 1.0, UpAxis::kY, &m, &error)) << error;
  EXPECT_NEAR(m.height, 0.1, 1e-6);
  // and a scene says so with `up`, refusing anything else with its line
  std::string text = kGood;
  text.replace(text.find("shape: cylinder\n  radius: 0.03\n  height: 0.12"),
               std::string("shape: cylinder\n  radius: 0.03\n  height: 0.12").size(), "shape: mesh\n  mesh: yup.obj\n  up: y");
  EXPECT_NEAR(LoadScene(WriteFile(dir + "/scene.yaml", text)).target.height, 0.1, 1e-6);
  text.replace(text.find("up: y"), 5, "up: w");
  try {
    LoadScene(WriteFile(dir + "/bad.yaml", text));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(HasProblem(e, 12, "expected z, y or x")) << e.what();
  }
}

}  // namespace
}  // namespace qtree::scene
