// Composing one MJCF model from a SceneSpec with tinyxml2.
#include "scene/mjcf_composer.h"

#include <dlfcn.h>

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "common/format.h"

namespace qtree::scene {

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string Num(double x) { return Format("%.9g", x); }

template <typename... T>
std::string Nums(T... xs) {
  std::string out;
  for (double x : {static_cast<double>(xs)...}) {
    if (!out.empty()) out += " ";
    out += Num(x);
  }
  return out;
}

std::string Rgba(const std::array<double, 4>& c) { return Nums(c[0], c[1], c[2], c[3]); }

XMLElement* Child(XMLElement* parent, const char* tag) {
  XMLElement* e = parent->FirstChildElement(tag);
  if (e == nullptr) e = parent->InsertNewChildElement(tag);
  return e;
}

// Quaternion (w x y z) of a rotation about z.
std::array<double, 4> YawQuat(double yaw) {
  return {std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};
}

}  // namespace

namespace {

// Whether `dir` holds qtree's data (the arm model).
bool HoldsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "mjcf" / "j2s7s300.xml", ec);
}

// The data folder of an installed qtree: share/qtree under a parent of the file holding this
// code (prefix/lib/libqtree.so, prefix/bin/qtree, prefix/lib/python3/dist-packages/qtree/...),
// unless that file lies in the build tree it was built in; "" when none.
std::string InstalledDataDir() {
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&InstalledDataDir), &info) == 0 || info.dli_fname == nullptr) return "";
  std::error_code ec;
  const fs::path self = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  if (ec) return "";
  const fs::path build = fs::weakly_canonical(fs::path(QTREE_BUILD_DIR), ec);
  if (!ec && self.string().rfind(build.string() + "/", 0) == 0) return "";
  for (fs::path dir = self.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
    if (HoldsData(dir / "share" / "qtree")) return (dir / "share" / "qtree").string();
  }
  return "";
}

}  // namespace

std::string DataDir() {
  if (const char* env = std::getenv("QTREE_DATA_DIR"); env != nullptr && *env != '\0') return env;
  static const std::string installed = InstalledDataDir();
  if (!installed.empty()) return installed;
  return QTREE_DATA_DIR;
}

std::string ArmModelPath() { return BundledArm().mjcf; }

namespace {

// Physics options.
void AddOptions(XMLElement* root, const SceneSpec& s) {
  XMLElement* option = Child(root, "option");
  option->SetAttribute("timestep", Num(s.physics.timestep).c_str());
  option->SetAttribute("integrator", s.physics.integrator.c_str());
  option->SetAttribute("impratio", Num(s.physics.impratio).c_str());
  option->SetAttribute("noslip_iterations", s.physics.noslip_iterations);
  if (s.physics.tolerance != 1e-8) option->SetAttribute("tolerance", Num(s.physics.tolerance).c_str());
  option->SetAttribute("gravity", Nums(0, 0, s.physics.gravity).c_str());
}

// MuJoCo 2.2's preallocated contact and constraint buffers, sized to the scene: its defaults
// (100 contacts, 500 constraint rows) overflow with about two dozen resting objects. A box or a
// cylinder rests on the table at up to 4 points, a mesh's hull at a few more; each contact takes
// 6 rows (condim 6, elliptic cone); the arm, the fingers and the held object add theirs, a weld
// 6 rows, the joint limits one each. A quarter more as margin, never below the defaults. The
// rows cost memory by their square (mjData's efc_AR), and every prefix state copies it.
void AddSizes(XMLElement* root, const SceneSpec& s) {
  int contacts = 24, rows = 160;  // the arm, the fingers, the object in the hand, the limits
  for (const ObjectSpec* o : s.Objects()) {
    const int points = o->shape == Shape::kMesh ? 6 : 4;
    contacts += points;
    rows += 6 * points;
  }
  if (s.physics.weld_grasp) rows += 6 * static_cast<int>(s.Objects().size());
  XMLElement* size = Child(root, "size");
  size->SetAttribute("nconmax", std::max(100, contacts + contacts / 4));
  size->SetAttribute("njmax", std::max(500, rows + rows / 4));
}

// Visual: off-screen buffer sized for rendering, soft light.
void AddVisual(XMLElement* root, const SceneSpec& s) {
  XMLElement* visual = root->InsertNewChildElement("visual");
  XMLElement* global = visual->InsertNewChildElement("global");
  global->SetAttribute("offwidth", s.render_width);
  global->SetAttribute("offheight", s.render_height);
  XMLElement* headlight = visual->InsertNewChildElement("headlight");
  headlight->SetAttribute("ambient", "0.25 0.25 0.27");
  headlight->SetAttribute("diffuse", "0.3 0.3 0.3");
  headlight->SetAttribute("specular", "0.1 0.1 0.1");
  XMLElement* quality = visual->InsertNewChildElement("quality");
  quality->SetAttribute("shadowsize", 1024);
  quality->SetAttribute("offsamples", 0);
}

// Assets: the table's texture, the objects' meshes (their files into out->files).
void AddAssets(XMLElement* root, const SceneSpec& s, ComposedModel* out) {
  XMLElement* asset = Child(root, "asset");
  XMLElement* tex = asset->InsertNewChildElement("texture");
  tex->SetAttribute("name", "table_tex");
  tex->SetAttribute("type", "2d");
  tex->SetAttribute("builtin", "checker");
  tex->SetAttribute("rgb1", "0.82 0.74 0.62");
  tex->SetAttribute("rgb2", "0.78 0.70 0.58");
  tex->SetAttribute("width", 256);
  tex->SetAttribute("height", 256);
  // a studio: a sky gradient all round and a grey checked floor
  XMLElement* sky = asset->InsertNewChildElement("texture");
  sky->SetAttribute("name", "sky_tex");
  sky->SetAttribute("type", "skybox");
  sky->SetAttribute("builtin", "gradient");
  sky->SetAttribute("rgb1", "0.62 0.74 0.86");
  sky->SetAttribute("rgb2", "0.96 0.97 0.98");
  sky->SetAttribute("width", 256);
  sky->SetAttribute("height", 1536);
  XMLElement* floor_tex = asset->InsertNewChildElement("texture");
  floor_tex->SetAttribute("name", "floor_tex");
  floor_tex->SetAttribute("type", "2d");
  floor_tex->SetAttribute("builtin", "checker");
  floor_tex->SetAttribute("rgb1", "0.56 0.58 0.6");
  floor_tex->SetAttribute("rgb2", "0.5 0.52 0.54");
  floor_tex->SetAttribute("width", 256);
  floor_tex->SetAttribute("height", 256);
  XMLElement* floor_mat = asset->InsertNewChildElement("material");
  floor_mat->SetAttribute("name", "floor_mat");
  floor_mat->SetAttribute("texture", "floor_tex");
  floor_mat->SetAttribute("texrepeat", "8 8");
  floor_mat->SetAttribute("reflectance", "0.08");
  XMLElement* mat = asset->InsertNewChildElement("material");
  mat->SetAttribute("name", "table_mat");
  mat->SetAttribute("texture", "table_tex");
  mat->SetAttribute("texrepeat", "6 6");
  for (const ObjectSpec* o : s.Objects()) {
    if (o->shape != Shape::kMesh) continue;
    const std::string file = o->name + ".stl";
    XMLElement* mesh = asset->InsertNewChildElement("mesh");
    mesh->SetAttribute("name", (o->name + "_mesh").c_str());
    mesh->SetAttribute("file", file.c_str());
    out->files[file] = o->mesh_stl;
  }
}

// The floor, the table (top plane, slab and legs) and the light, first in the world body.
void AddTable(XMLDocument& doc, XMLElement* world, const SceneSpec& s) {
  // a geom first in the world body; `rgba` given: a visual one, with no contacts
  auto geom = [&](const std::string& name, const char* type, const std::string& size, const std::string& pos,
                  const char* rgba) {
    XMLElement* e = doc.NewElement("geom");
    world->InsertFirstChild(e);
    e->SetAttribute("name", name.c_str());
    e->SetAttribute("type", type);
    e->SetAttribute("size", size.c_str());
    e->SetAttribute("pos", pos.c_str());
    if (rgba != nullptr) {
      e->SetAttribute("rgba", rgba);
      e->SetAttribute("contype", 0);
      e->SetAttribute("conaffinity", 0);
    }
    return e;
  };
  const double tx = s.table.center[0], ty = s.table.center[1], th = s.table.height;
  const double hx = 0.5 * s.table.size[0], hy = 0.5 * s.table.size[1];
  for (int k = 0; k < 4; ++k) {
    const double lx = tx + (k % 2 ? 1 : -1) * (hx - 0.05), ly = ty + (k / 2 ? 1 : -1) * (hy - 0.05);
    geom("table_leg_" + std::to_string(k), "box", Nums(0.03, 0.03, 0.5 * th - 0.02), Nums(lx, ly, 0.5 * th - 0.02),
         "0.45 0.35 0.25 1");
  }
  geom("table_slab", "box", Nums(hx, hy, 0.02), Nums(tx, ty, th - 0.0201), "0.55 0.42 0.3 1");
  // a plane's third size is only the spacing of the quads it is drawn with (collisions take the
  // plane whole); with directional lights only, a finer grid draws the same picture, and at 2
  // and 5 cm the two planes were most of every frame's triangles
  XMLElement* top = geom("table_top", "plane", Nums(hx, hy, 0.25), Nums(tx, ty, th), nullptr);
  top->SetAttribute("material", "table_mat");
  top->SetAttribute("condim", 3);
  XMLElement* floor = geom("floor", "plane", "4 4 1", Nums(0, 0, 0), "1 1 1 1");
  floor->SetAttribute("material", "floor_mat");
  // a key light from above the front that casts the shadows, and a soft fill from the side
  auto light = [&](const char* name, const std::string& pos, const char* dir, const char* diffuse, bool shadow) {
    XMLElement* l = doc.NewElement("light");
    world->InsertFirstChild(l);
    l->SetAttribute("name", name);
    l->SetAttribute("pos", pos.c_str());
    l->SetAttribute("dir", dir);
    l->SetAttribute("directional", "true");
    l->SetAttribute("diffuse", diffuse);
    l->SetAttribute("specular", "0.2 0.2 0.2");
    l->SetAttribute("castshadow", shadow ? "true" : "false");
  };
  light("key", Nums(tx + 1.0, ty - 1.0, th + 2.5), "-0.35 0.35 -0.87", "0.55 0.55 0.52", true);
  light("fill", Nums(tx - 1.0, ty + 1.5, th + 1.5), "0.4 -0.6 -0.7", "0.25 0.26 0.3", false);
}

// Relocation slots and the final place as flat, contact-free markers.
void AddMarkers(XMLElement* world, const SceneSpec& s) {
  const double th = s.table.height;
  for (size_t k = 0; k < s.zone.slots.size(); ++k) {
    XMLElement* m = world->InsertNewChildElement("site");
    m->SetAttribute("name", ("slot_" + std::to_string(k + 1)).c_str());
    m->SetAttribute("type", "cylinder");
    m->SetAttribute("size", "0.02 0.0005");
    m->SetAttribute("pos", Nums(s.zone.slots[k][0], s.zone.slots[k][1], th + 0.0005).c_str());
    m->SetAttribute("rgba", "0.3 0.3 0.8 0.5");
  }
  XMLElement* place = world->InsertNewChildElement("site");
  place->SetAttribute("name", "target_place");
  place->SetAttribute("type", "cylinder");
  place->SetAttribute("size", Nums(s.target.FootprintRadius(), 0.0005).c_str());
  place->SetAttribute("pos", Nums(s.target_place[0], s.target_place[1], th + 0.0005).c_str());
  place->SetAttribute("rgba", "0.2 0.8 0.3 0.35");
}

// The objects (free, or fixed where the spec says); returns their rest poses for the keyframe.
std::string AddObjects(XMLElement* world, const SceneSpec& s) {
  std::string key_qpos;
  for (const ObjectSpec* o : s.Objects()) {
    auto c = s.RestingCenter(*o);
    auto q = YawQuat(o->yaw);
    if (o->fixed) {
      c = {o->fixed_pose[0], o->fixed_pose[1], o->fixed_pose[2]};
      q = {o->fixed_pose[3], o->fixed_pose[4], o->fixed_pose[5], o->fixed_pose[6]};
    }
    XMLElement* body = world->InsertNewChildElement("body");
    body->SetAttribute("name", o->name.c_str());
    body->SetAttribute("pos", Nums(c[0], c[1], c[2]).c_str());
    body->SetAttribute("quat", Nums(q[0], q[1], q[2], q[3]).c_str());
    if (!o->fixed) {
      XMLElement* joint = body->InsertNewChildElement("freejoint");
      joint->SetAttribute("name", (o->name + "_joint").c_str());
    }
    XMLElement* geom = body->InsertNewChildElement("geom");
    geom->SetAttribute("name", o->name.c_str());
    switch (o->shape) {
      case Shape::kCylinder:
        geom->SetAttribute("type", "cylinder");
        geom->SetAttribute("size", Nums(o->radius, 0.5 * o->height).c_str());
        break;
      case Shape::kBox:
        geom->SetAttribute("type", "box");
        geom->SetAttribute("size", Nums(0.5 * o->box[0], 0.5 * o->box[1], 0.5 * o->box[2]).c_str());
        break;
      case Shape::kMesh:
        geom->SetAttribute("type", "mesh");
        geom->SetAttribute("mesh", (o->name + "_mesh").c_str());
        geom->SetAttribute("pos", Nums(0, 0, -0.5 * o->height).c_str());
        break;
    }
    geom->SetAttribute("mass", Num(o->mass).c_str());
    geom->SetAttribute("friction", Nums(o->friction, 0.005, 0.001).c_str());
    geom->SetAttribute("condim", 6);
    geom->SetAttribute("rgba", Rgba(o->rgba).c_str());
    if (!o->fixed) key_qpos += " " + Nums(c[0], c[1], c[2], q[0], q[1], q[2], q[3]);
  }
  return key_qpos;
}

// The hand's pads: the geoms of the finger bodies (childclass "finger") that collide, with the
// surface friction (sliding, torsional, rolling) and solref the arm model gives them.
struct Pad {
  std::string geom;
  std::array<double, 3> friction = {1.0, 0.005, 0.0001};
  std::array<double, 2> solref = {0.02, 1.0};
};

// Up to n numbers of an attribute ("" or absent: `fallback` unchanged).
template <size_t N>
std::array<double, N> ReadNumbers(const XMLElement* e, const char* attribute, std::array<double, N> fallback) {
  const char* text = e != nullptr ? e->Attribute(attribute) : nullptr;
  if (text == nullptr) return fallback;
  std::istringstream in(text);
  for (size_t k = 0; k < N; ++k) {
    double x;
    if (!(in >> x)) break;
    fallback[k] = x;
  }
  return fallback;
}

// The default class of that name anywhere under `defaults`, or nullptr.
const XMLElement* FindDefault(const XMLElement* defaults, const std::string& name) {
  for (const XMLElement* d = defaults != nullptr ? defaults->FirstChildElement("default") : nullptr; d != nullptr;
       d = d->NextSiblingElement("default")) {
    const char* c = d->Attribute("class");
    if (c != nullptr && name == c) return d;
    if (const XMLElement* inner = FindDefault(d, name)) return inner;
  }
  return nullptr;
}

void CollectPads(const XMLElement* body, bool in_finger, const Pad& surface, std::vector<Pad>* pads) {
  for (const XMLElement* b = body->FirstChildElement("body"); b != nullptr; b = b->NextSiblingElement("body")) {
    const char* cc = b->Attribute("childclass");
    const bool finger = in_finger || (cc != nullptr && std::string(cc) == "finger");
    if (finger) {
      for (const XMLElement* g = b->FirstChildElement("geom"); g != nullptr; g = g->NextSiblingElement("geom")) {
        const char* cls = g->Attribute("class");
        if (g->Attribute("name") == nullptr || (cls != nullptr && std::string(cls) != "finger") ||
            g->IntAttribute("contype", 1) == 0) {
          continue;
        }
        Pad pad = surface;
        pad.geom = g->Attribute("name");
        pad.friction = ReadNumbers(g, "friction", pad.friction);
        pad.solref = ReadNumbers(g, "solref", pad.solref);
        pads->push_back(pad);
      }
    }
    CollectPads(b, finger, surface, pads);
  }
}

// The pads of the arm model in `root`.
std::vector<Pad> HandPads(const XMLElement* root) {
  Pad surface;
  const XMLElement* finger = FindDefault(root->FirstChildElement("default"), "finger");
  const XMLElement* geom = finger != nullptr ? finger->FirstChildElement("geom") : nullptr;
  surface.friction = ReadNumbers(geom, "friction", surface.friction);
  surface.solref = ReadNumbers(geom, "solref", surface.solref);
  std::vector<Pad> pads;
  CollectPads(root->FirstChildElement("worldbody"), false, surface, &pads);
  return pads;
}

// Where an object may stand at rest: where it starts, and a slot (an obstacle) or the final
// place (the target).
std::vector<std::array<double, 2>> RestPlaces(const SceneSpec& s, const ObjectSpec& o) {
  std::vector<std::array<double, 2>> at = {o.xy};
  if (o.is_target) at.push_back(s.target_place);
  if (!o.is_target && !o.is_fixture && !o.fixed) at.insert(at.end(), s.zone.slots.begin(), s.zone.slots.end());
  return at;
}

// Whether two objects can stand within `gap` of each other (their footprints' circles), one of
// them where it starts: the object pairs that meet without a move failing.
bool Neighbours(const SceneSpec& s, const ObjectSpec& a, const ObjectSpec& b, double gap) {
  const double reach = a.FootprintRadius() + b.FootprintRadius() + gap;
  auto near = [&](const std::array<double, 2>& p, const std::vector<std::array<double, 2>>& qs) {
    for (const auto& q : qs) {
      if (std::hypot(p[0] - q[0], p[1] - q[1]) < reach) return true;
    }
    return false;
  };
  return near(a.xy, RestPlaces(s, b)) || near(b.xy, RestPlaces(s, a));
}

// One explicit contact pair: the sliding friction from both surfaces (SurfaceFriction), the
// torsional and rolling coefficients the larger of the two (MuJoCo's own rule), condim 6 as an
// object's contacts have, and the contact's time constant `solref` (see AddContactPairs).
void AddPair(XMLElement* contact, const std::string& g1, const std::string& g2, double mu1, double mu2,
             double torsion, double roll, double solref) {
  XMLElement* pair = contact->InsertNewChildElement("pair");
  pair->SetAttribute("geom1", g1.c_str());
  pair->SetAttribute("geom2", g2.c_str());
  pair->SetAttribute("condim", 6);
  const double mu = SurfaceFriction(mu1, mu2);
  pair->SetAttribute("friction", Nums(mu, mu, torsion, roll, roll).c_str());
  pair->SetAttribute("solref", Nums(solref, 1.0).c_str());
}

// The pairs' time constants in a perturbed world (PhysicsSpec::contact_time_scale).
double Scaled(double solref, const SceneSpec& s) { return solref * s.physics.contact_time_scale; }

// Friction between two surfaces, from both (see SurfaceFriction): every contact of an object
// with the hand's pads, the table top, the fixtures and the objects it stands beside is an
// explicit pair with its own coefficient, so an object's friction reaches its contacts. Pairs
// grow with the objects times the pads, not with the objects squared (neighbours only); a
// pair of two bodies that never move (the table, fixed objects) is left out. Contacts not
// paired here (the arm's links, two objects meeting in a carry) keep MuJoCo's rule, the larger
// coefficient: each of them fails the move whatever its friction.
// A contact's time constant: at the pads the pads' own (the hand's rubber is what yields in a
// grip; the held object is far stiffer), elsewhere the mean of the two surfaces' as MuJoCo
// mixes them. A grip as soft as MuJoCo's default lets a carried object ratchet along the
// fingers a little at every acceleration (4.8 mm over scenario 2's longest carry at 0.015 s,
// more at finer steps); at the pads' 0.005 s it stays near 1 mm at every step (motion/README.md).
void AddContactPairs(XMLElement* root, const SceneSpec& s) {
  constexpr double kObjectTorsion = 0.005, kObjectRoll = 0.001, kObjectSolref = 0.02;
  constexpr double kTableTorsion = 0.005, kTableRoll = 0.0001, kTableSolref = 0.02;
  // m between footprints: a nudge the others check allows (5 mm) and a set-down off its place
  // by as much as the place check allows (2 cm)
  constexpr double kNeighbourGap = 0.025;
  const std::vector<Pad> pads = HandPads(root);
  XMLElement* contact = Child(root, "contact");
  const std::vector<const ObjectSpec*> objects = s.Objects();
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectSpec& o = *objects[i];
    for (const Pad& pad : pads) {
      AddPair(contact, o.name, pad.geom, o.friction, pad.friction[0], std::max(kObjectTorsion, pad.friction[1]),
              std::max(kObjectRoll, pad.friction[2]), Scaled(pad.solref[0], s));
    }
    if (!o.fixed) {
      AddPair(contact, o.name, "table_top", o.friction, s.table.friction, std::max(kObjectTorsion, kTableTorsion),
              std::max(kObjectRoll, kTableRoll), Scaled(0.5 * (kObjectSolref + kTableSolref), s));
    }
    for (size_t j = i + 1; j < objects.size(); ++j) {
      const ObjectSpec& p = *objects[j];
      if ((o.fixed && p.fixed) || !(o.is_fixture || p.is_fixture || Neighbours(s, o, p, kNeighbourGap))) continue;
      AddPair(contact, o.name, p.name, o.friction, p.friction, kObjectTorsion, kObjectRoll, Scaled(kObjectSolref, s));
    }
  }
}

// With physics.grasp = weld only: one inactive weld per object, so that the hand holds what the
// fingers hold (see World::SetWeld).
void AddWelds(XMLElement* root, const SceneSpec& s) {
  XMLElement* equality = Child(root, "equality");
  for (const ObjectSpec* o : s.Objects()) {
    if (o->fixed || o->is_fixture) continue;
    XMLElement* weld = equality->InsertNewChildElement("weld");
    weld->SetAttribute("name", ("hold_" + o->name).c_str());
    weld->SetAttribute("body1", s.Arm().hand.c_str());
    weld->SetAttribute("body2", o->name.c_str());
    weld->SetAttribute("active", "false");
  }
}

// The scene's cameras; a default one framing the table and arm when the scene names none.
void AddCameras(XMLElement* world, const SceneSpec& s) {
  const double tx = s.table.center[0], ty = s.table.center[1], th = s.table.height;
  std::vector<CameraSpec> cameras = s.cameras;
  if (cameras.empty()) {
    CameraSpec def;
    def.name = "overview";
    def.lookat = {tx, ty, th + 0.1};
    def.position = {tx + 1.3, ty - 1.1, th + 1.0};
    def.fovy = 45.0;
    cameras.push_back(def);
  }
  for (const CameraSpec& c : cameras) {
    // a camera looks along its -z: build the frame from the viewing direction
    const double dx = c.lookat[0] - c.position[0], dy = c.lookat[1] - c.position[1],
                 dz = c.lookat[2] - c.position[2];
    const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double zx = -dx / n, zy = -dy / n, zz = -dz / n;
    double xx = -zy, xy = zx, xz = 0.0;  // x = up(0,0,1) cross z, horizontal
    double xn = std::hypot(xx, xy);
    if (xn < 1e-9) {
      xx = 1.0;
      xy = 0.0;
      xn = 1.0;
    }
    xx /= xn;
    xy /= xn;
    const double yx = zy * xz - zz * xy, yy = zz * xx - zx * xz, yz = zx * xy - zy * xx;
    XMLElement* cam = world->InsertNewChildElement("camera");
    cam->SetAttribute("name", c.name.c_str());
    cam->SetAttribute("pos", Nums(c.position[0], c.position[1], c.position[2]).c_str());
    cam->SetAttribute("xyaxes", Nums(xx, xy, xz, yx, yy, yz).c_str());
    cam->SetAttribute("fovy", Num(c.fovy).c_str());
  }
}

// The keyframe: the arm's home pose followed by every object at rest (`objects_qpos`).
void SetHomeKey(XMLElement* root, const std::string& arm_path, const std::string& objects_qpos,
                ComposedModel* out) {
  XMLElement* keyframe = root->FirstChildElement("keyframe");
  XMLElement* home = keyframe ? keyframe->FirstChildElement("key") : nullptr;
  if (home == nullptr || home->Attribute("qpos") == nullptr) {
    throw std::runtime_error("arm model " + arm_path + " has no home keyframe");
  }
  std::istringstream arm_q(home->Attribute("qpos"));
  for (double x; arm_q >> x;) out->home_q.push_back(x);
  home->SetAttribute("qpos", (std::string(home->Attribute("qpos")) + objects_qpos).c_str());
}

// The files the arm's own assets name (meshes, height fields, skins, textures), read from where
// its MJCF says (relative to its folder and the compiler's meshdir, texturedir or assetdir) and
// carried in the composed model under names of their own, so that the arm composes wherever
// the scene is.
void CarryArmAssets(XMLElement* root, const std::string& arm_path, ComposedModel* out) {
  XMLElement* compiler = root->FirstChildElement("compiler");
  auto dir_of = [&](const char* key) -> std::string {
    if (compiler == nullptr) return "";
    if (const char* d = compiler->Attribute(key)) return d;
    if (const char* d = compiler->Attribute("assetdir")) return d;
    return "";
  };
  const fs::path arm_dir = fs::path(arm_path).parent_path();
  const std::string mesh_dir = dir_of("meshdir"), texture_dir = dir_of("texturedir");
  int carried = 0;
  for (XMLElement* asset = root->FirstChildElement("asset"); asset != nullptr;
       asset = asset->NextSiblingElement("asset")) {
    for (XMLElement* e = asset->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string kind = e->Name();
      const bool texture = kind == "texture";
      if (kind != "mesh" && kind != "hfield" && kind != "skin" && !texture) continue;
      for (const char* key : {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"}) {
        const char* file = e->Attribute(key);
        if (file == nullptr) continue;
        fs::path where(file);
        if (where.is_relative()) where = arm_dir / (texture ? texture_dir : mesh_dir) / where;
        std::ifstream in(where, std::ios::binary);
        std::ostringstream bytes;
        bytes << in.rdbuf();
        if (!in) {
          throw InputError({InputProblem{arm_path, e->GetLineNum(), 0,
                                         Format("%s '%s': cannot read its file %s", kind.c_str(),
                                                e->Attribute("name") ? e->Attribute("name") : "", where.string().c_str())}});
        }
        const std::string name = Format("arm_asset_%d_", carried++) + where.filename().string();
        out->files[name] = bytes.str();
        e->SetAttribute(key, name.c_str());
      }
    }
  }
  if (compiler != nullptr) {
    for (const char* key : {"meshdir", "texturedir", "assetdir"}) compiler->DeleteAttribute(key);
  }
}

}  // namespace

double SurfaceFriction(double a, double b) { return std::sqrt(a * b); }

ComposedModel ComposeMjcf(const SceneSpec& s) {
  XMLDocument doc;
  const std::string arm_path = s.Arm().mjcf;
  if (doc.LoadFile(arm_path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("cannot read the arm model " + arm_path + ": " + doc.ErrorStr());
  }
  XMLElement* root = doc.RootElement();
  root->SetAttribute("model", s.name.c_str());
  ComposedModel out;
  out.arm = s.arm ? s.arm : BundledArmShared();
  CarryArmAssets(root, arm_path, &out);
  AddOptions(root, s);
  AddSizes(root, s);
  AddVisual(root, s);
  AddAssets(root, s, &out);
  // world: light, floor, table (top plane and legs), arm base placement, objects, cameras
  XMLElement* world = Child(root, "worldbody");
  XMLElement* arm = world->FirstChildElement("body");
  if (arm == nullptr) throw std::runtime_error("arm model " + arm_path + " has no body");
  arm->SetAttribute("pos", Nums(s.robot_xy[0], s.robot_xy[1], s.table.height).c_str());
  const auto q_base = YawQuat(s.robot_yaw);
  arm->SetAttribute("quat", Nums(q_base[0], q_base[1], q_base[2], q_base[3]).c_str());

  AddTable(doc, world, s);
  AddMarkers(world, s);
  const std::string objects_qpos = AddObjects(world, s);
  AddContactPairs(root, s);
  if (s.physics.weld_grasp) AddWelds(root, s);
  AddCameras(world, s);
  SetHomeKey(root, arm_path, objects_qpos, &out);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

void WriteComposedModel(const ComposedModel& model, const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError({InputProblem{path, 0, 0, "output folder does not exist"}});
  }
  std::vector<std::pair<fs::path, fs::path>> moves;
  auto stage = [&](const fs::path& final_path, const std::string& bytes) {
    const fs::path tmp = final_path.string() + ".tmp";
    std::ofstream out(tmp, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      for (const auto& m : moves) fs::remove(m.first, ec);
      fs::remove(tmp, ec);
      throw InputError({InputProblem{final_path.string(), 0, 0, "cannot write file"}});
    }
    moves.emplace_back(tmp, final_path);
  };
  for (const auto& [name, bytes] : model.files) stage(dir / name, bytes);
  stage(target, model.xml);
  for (const auto& [tmp, final_path] : moves) fs::rename(tmp, final_path);
}

}  // namespace qtree::scene
