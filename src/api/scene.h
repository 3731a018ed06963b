// A scene: loaded and checked once, shared by every oracle, plan and drawing made from it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/generate_options.h"

namespace qtree::scene {
struct SceneSpec;
}

namespace qtree::api {

// A checked scene (immutable; copies share it).
class Scene {
 public:
  // Reads and checks a scene file; throws InputError naming the file, the line and every
  // problem found.
  static Scene Load(const std::string& path);
  // The same from the scene's YAML text: `label` names it in messages and gives its default
  // name; relative mesh paths start at `base_dir`.
  static Scene FromString(const std::string& yaml, const std::string& label = "<string>",
                          const std::string& base_dir = ".");
  // Wraps a scene made in code (a generator's).
  explicit Scene(scene::SceneSpec spec);

  const std::string& name() const;   // the scene's name (a folder under renders/)
  const std::string& file() const;   // the file it came from (the label for a string)
  std::string target() const;        // the target's name
  std::vector<std::string> obstacles() const;  // relocatable objects, in file order
  std::vector<std::string> fixtures() const;   // objects never relocated
  // The scene as the YAML text LoadScene reads back to the same scene (every key; numbers to 6
  // significant digits).
  std::string ToYaml(const std::string& comment = "") const;
  // The world of `seed` drawn from the scene's uncertainty (`uncertainty:`, its defaults when the
  // scene states none): frictions, masses, poses, the table's height, the contacts' stiffness
  // (scene/perturb.h). `scale` widens every range (0: this scene, bit for bit). Throws
  // InputError when scale is negative or past 10.
  Scene Perturbed(uint64_t seed, double scale = 1.0) const;

  const scene::SceneSpec& spec() const { return *spec_; }
  const std::shared_ptr<const scene::SceneSpec>& shared() const { return spec_; }

 private:
  Scene() = default;
  std::shared_ptr<const scene::SceneSpec> spec_;
};

// How one object came to rest when the scene settled.
struct RestingObject {
  std::string name;
  std::string shape;                 // cylinder, box, mesh or fixture
  bool target = false;
  bool fixture = false;
  double distance_from_base = 0.0;   // horizontal distance of its axis from the arm base (m)
  double moved = 0.0;                // displacement of its centre during settling (m)
  double tilt_deg = 0.0;             // tilt of its axis from vertical after settling (deg)
  double levelled_deg = 0.0;         // a mesh: how far its file's down was turned at loading to
                                     // stand it on the hull face it rests on (deg)
  std::vector<std::string> touching; // bodies it touches at the end ("world": the table)

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("name", &RestingObject::name, "the object");
    v("shape", &RestingObject::shape, "cylinder, box, mesh or fixture");
    v("target", &RestingObject::target, "it is the target");
    v("fixture", &RestingObject::fixture, "it is a fixture");
    v("distance_from_base", &RestingObject::distance_from_base, "horizontal distance of its axis from the arm base (m)");
    v("moved", &RestingObject::moved, "displacement of its centre during settling (m)");
    v("tilt_deg", &RestingObject::tilt_deg, "tilt of its axis from vertical after settling (deg)");
    v("levelled_deg", &RestingObject::levelled_deg, "a mesh: how far its file's down was turned at loading (deg)");
    v("touching", &RestingObject::touching, "bodies it touches at the end (world: the table)");
  }
};

// What `scene check` reports: the compiled model and one second of settling with the arm at home.
struct SceneReport {
  std::string scene;                 // the scene's name
  std::string file;
  size_t obstacles = 0, fixtures = 0;
  std::string target;
  double settle_seconds = 0.0;
  int bodies = 0, dofs = 0;
  std::vector<RestingObject> objects;  // target first, then obstacles and fixtures
  size_t arm_contacts = 0;             // contacts of the arm with objects or the table

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("scene", &SceneReport::scene, "the scene's name");
    v("file", &SceneReport::file, "its file");
    v("obstacles", &SceneReport::obstacles, "obstacles");
    v("fixtures", &SceneReport::fixtures, "fixtures");
    v("target", &SceneReport::target, "the target");
    v("settle_seconds", &SceneReport::settle_seconds, "simulated seconds of settling");
    v("bodies", &SceneReport::bodies, "bodies of the compiled model");
    v("dofs", &SceneReport::dofs, "degrees of freedom");
    v("objects", &SceneReport::objects, "target first, then obstacles and fixtures");
    v("arm_contacts", &SceneReport::arm_contacts, "contacts of the arm with objects or the table");
  }

  std::string ToJson() const;  // the JSON of `qtree scene check --json`
  std::string ToText() const;  // what `qtree scene check` prints
};

// Compiles the scene, settles it for a second and reports how every object rests.
SceneReport CheckScene(const Scene& scene);

// Writes the composed MJCF (and its mesh files) to `out` after MuJoCo compiled it; returns the
// number of mesh files written.
size_t WriteMjcf(const Scene& scene, const std::string& out);

// Draws the scene at rest (after `settle` s of physics) from `camera` ("" the default view)
// into the PNG `out`.
void RenderScene(const Scene& scene, const std::string& out, const std::string& camera, int width, int height,
                 double settle);

// A random valid cluttered scene of `obstacles` obstacles, deterministic in `seed`, for `arm` (a
// bundled arm by name; "": the Jaco2).
Scene GenerateScene(int obstacles, uint64_t seed, const std::string& arm = "");

// The deepest optimum `scene generate --level` lays out.
int MaxGeneratedLevel();

// What `scene generate --level` asks: a layout whose unique optimum has a level (obstacles,
// level, seed, physics, max_draws, threads, and `meshes`: a folder of household meshes, "" for
// none, DataDir() + "/assets" for the bundled ones). The generator's own struct.
using GenerateOptions = qtree::GenerateOptions;

// One drawn layout's fate (draw, layout_seed, kept, verdict, oracle_calls, seconds).
using GenerateDraw = qtree::GenerateDraw;

// The kept layout (found) and every draw.
struct GeneratedScene {
  bool found = false;
  std::vector<std::string> optimum;  // target last
  std::string proof;
  std::vector<GenerateDraw> draws;
  double seconds = 0.0;
  std::string yaml;                  // the scene file's text, with a header on how it was made
};

// Draws layouts until the motion layer proves one's unique optimum at options.level;
// `progress` hears of every draw.
GeneratedScene GenerateSolvable(const GenerateOptions& options,
                                const std::function<void(const GenerateDraw&)>& progress = {});

}  // namespace qtree::api
