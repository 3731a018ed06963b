// Off-screen rendering with OSMesa.
#include "render/renderer.h"

#include <GL/osmesa.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include "common/error.h"

namespace qtree::render {

struct OffscreenRenderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<uint8_t> gl_buffer;  // the context's own colour buffer (unused by MuJoCo's FBO)
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  bool scene_made = false, context_made = false;
  int width = 0, height = 0;
  bool shadows = true;
  bool reflections = true;
};

OffscreenRenderer::OffscreenRenderer(const sim::World& world, int width, int height, bool draft)
    : impl_(std::make_unique<Impl>()) {
  const mjModel* m = world.model();
  if (width < 1 || height < 1) throw RenderError("image size must be positive");
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    throw RenderError("requested " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the model's off-screen buffer " +
                      std::to_string(m->vis.global.offwidth) + "x" +
                      std::to_string(m->vis.global.offheight) +
                      " (set render: {width, height} in the scene)");
  }
  impl_->width = width;
  impl_->height = height;
  // the GL context first, made current, then MuJoCo's contexts on it
  impl_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (impl_->gl == nullptr) throw RenderError("cannot create an OSMesa context (is libosmesa6 installed?)");
  impl_->gl_buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->gl, impl_->gl_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->gl);
    throw RenderError("cannot make the OSMesa context current");
  }
  const sim::MujocoHooks hooks;
  mjv_defaultScene(&impl_->scene);
  mjv_defaultCamera(&impl_->camera);
  mjv_defaultOption(&impl_->option);
  mjr_defaultContext(&impl_->context);
  mjv_makeScene(m, &impl_->scene, 4000);
  impl_->scene_made = true;
  // the context's built-in shapes are made here, from the model's quality
  mjModel* drawn = draft ? mj_copyModel(nullptr, m) : nullptr;
  if (drawn != nullptr) {
    drawn->vis.quality.numslices = std::min(drawn->vis.quality.numslices, 16);
    drawn->vis.quality.numstacks = std::min(drawn->vis.quality.numstacks, 8);
  }
  mjr_makeContext(drawn != nullptr ? drawn : m, &impl_->context, height >= 600 ? mjFONTSCALE_200 : mjFONTSCALE_150);
  if (drawn != nullptr) mj_deleteModel(drawn);
  impl_->context_made = true;
  if (draft) {
    // the table's and the floor's textures sampled from their full-size level only: a sixth
    // less work per frame than MuJoCo's trilinear filter, the same picture to a few levels
    for (int i = 0; i < impl_->context.ntexture; ++i) {
      if (impl_->context.textureType[i] != mjTEXTURE_2D) continue;
      glBindTexture(GL_TEXTURE_2D, impl_->context.texture[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("MuJoCo could not select its off-screen buffer");
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  const sim::MujocoHooks hooks;
  if (impl_->context_made) mjr_freeContext(&impl_->context);
  if (impl_->scene_made) mjv_freeScene(&impl_->scene);
  if (impl_->gl != nullptr) OSMesaDestroyContext(impl_->gl);
}

namespace {

// Tints and labels the highlighted bodies' geoms and adds the polylines as capsules.
void Decorate(const mjModel* m, mjvScene* scn, const Decorations& d) {
  for (const Decorations::Highlight& h : d.highlights) {
    const int body = mj_name2id(m, mjOBJ_BODY, h.body.c_str());
    if (body < 0) continue;
    bool labelled = false;
    for (int i = 0; i < scn->ngeom; ++i) {
      mjvGeom& g = scn->geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.objid < 0 || m->geom_bodyid[g.objid] != body) continue;
      for (int c = 0; c < 4; ++c) g.rgba[c] = h.rgba[c];
      g.emission = h.emission;
      if (!labelled && !h.label.empty()) {
        std::snprintf(g.label, sizeof g.label, "%s", h.label.c_str());
        labelled = true;
      }
    }
  }
  for (const Decorations::Polyline& l : d.lines) {
    for (size_t i = 0; i + 1 < l.points.size() && scn->ngeom < scn->maxgeom; ++i) {
      mjvGeom* g = &scn->geoms[scn->ngeom++];
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, l.rgba.data());
      const auto& p = l.points[i];
      const auto& q = l.points[i + 1];
      mjv_makeConnector(g, mjGEOM_CAPSULE, l.width, p[0], p[1], p[2], q[0], q[1], q[2]);
      g->category = mjCAT_DECOR;
      g->emission = 0.4f;
      if (i == 0 && !l.label.empty()) std::snprintf(g->label, sizeof g->label, "%s", l.label.c_str());
    }
  }
}

}  // namespace

Image OffscreenRenderer::Draw(const sim::World& world, mjvCamera* cam, const Decorations& decorations) {
  const sim::MujocoHooks hooks;
  const mjModel* m = world.model();
  OSMesaMakeCurrent(impl_->gl, impl_->gl_buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height);
  mjv_updateScene(m, const_cast<mjData*>(world.data()), &impl_->option, nullptr, cam, mjCAT_ALL,
                  &impl_->scene);
  Decorate(m, &impl_->scene, decorations);
  impl_->scene.flags[mjRND_SHADOW] = impl_->shadows ? 1 : 0;
  impl_->scene.flags[mjRND_REFLECTION] = impl_->reflections ? 1 : 0;
  const mjrRect viewport = {0, 0, impl_->width, impl_->height};
  mjr_render(viewport, &impl_->scene, &impl_->context);
  if (!decorations.caption.empty()) {
    mjr_overlay(mjFONT_SHADOW, mjGRID_TOPLEFT, viewport, decorations.caption.c_str(),
                decorations.caption_right.empty() ? nullptr : decorations.caption_right.c_str(), &impl_->context);
  }
  Image image;
  image.width = impl_->width;
  image.height = impl_->height;
  std::vector<uint8_t> bottom_up(static_cast<size_t>(image.width) * image.height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &impl_->context);
  // MuJoCo reads rows bottom-up: flip them
  image.rgb.resize(bottom_up.size());
  const size_t row = static_cast<size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(&image.rgb[y * row], &bottom_up[(image.height - 1 - y) * row], row);
  }
  return image;
}

void OffscreenRenderer::set_shadows(bool on) { impl_->shadows = on; }
void OffscreenRenderer::set_reflections(bool on) { impl_->reflections = on; }

Image OffscreenRenderer::Render(const sim::World& world, const std::string& camera, const Decorations& decorations) {
  const mjModel* m = world.model();
  mjvCamera& cam = impl_->camera;
  if (camera.empty() && m->ncam == 0) {
    mjv_defaultFreeCamera(m, &cam);
  } else {
    const int id = camera.empty() ? 0 : mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
    if (id < 0) throw RenderError("no camera named '" + camera + "' in the scene");
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = id;
  }
  return Draw(world, &cam, decorations);
}

Image OffscreenRenderer::Render(const sim::World& world, const FreeView& view, const Decorations& decorations) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = view.lookat[k];
  cam.distance = view.distance;
  cam.azimuth = view.azimuth;
  cam.elevation = view.elevation;
  return Draw(world, &cam, decorations);
}

Image OffscreenRenderer::RenderFromAbove(const sim::World& world, const TopView& view, const Decorations& decorations) {
  // straight down, +x to the right in the picture, +y up
  return Render(world, FreeView{view.center, view.height, 90.0, -90.0}, decorations);
}

void StartDriver() {
  static std::once_flag started;
  std::call_once(started, [] {
    // a small context that draws once: the driver's screen and its queues start here
    OSMesaContext gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (gl == nullptr) return;  // the renderer says why when it is made
    std::vector<uint8_t> buffer(4 * 4 * 4);
    if (OSMesaMakeCurrent(gl, buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      glClear(GL_COLOR_BUFFER_BIT);
      glFinish();
    }
    OSMesaDestroyContext(gl);
  });
}

}  // namespace qtree::render
