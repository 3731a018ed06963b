// Composing one MJCF model (arm, table, objects, cameras) from a SceneSpec.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/arm_description.h"
#include "scene/scene_spec.h"

namespace qtree::scene {

// A composed model: the MJCF text and the files it refers to (mesh STLs), by file name.
struct ComposedModel {
  std::string xml;
  std::map<std::string, std::string> files;
  std::vector<double> home_q;  // the arm's home joint positions (qpos of the arm's joints)
  std::shared_ptr<const ArmDescription> arm;  // the arm it holds (null: the bundled Jaco2)
};

// Folder holding mjcf/, scenes/ and assets/ (QTREE_DATA_DIR, or the source tree).
std::string DataDir();

// Path of the bundled arm model (its description's mjcf: mjcf/j2s7s300.xml under DataDir()).
std::string ArmModelPath();

// The sliding friction of a contact between two surfaces of coefficients `a` and `b`: their
// geometric mean, sqrt(a b), the mixing rule of Box2D (b2MixFriction) and the square root of
// Bullet's product rule. Either surface near zero makes the pair slippery, and a surface
// against one of its own kind keeps its coefficient.
double SurfaceFriction(double a, double b);

// Composes the scene into one MJCF that stock MuJoCo 2.2 loads. The table top is a plane;
// each object is a free body named after it; the `home` keyframe holds the arm's home pose and
// every object at rest. Throws std::runtime_error if the arm model cannot be read.
ComposedModel ComposeMjcf(const SceneSpec& scene);

// Writes the model to `path` and its mesh files beside it; all or nothing (temporary files are
// renamed into place last). Throws InputError naming the path when it cannot be written.
void WriteComposedModel(const ComposedModel& model, const std::string& path);

}  // namespace qtree::scene
