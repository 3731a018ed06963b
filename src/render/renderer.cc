// Off-screen rendering with OSMesa.
#include "render/renderer.h"

#include <GL/osmesa.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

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
};

OffscreenRenderer::OffscreenRenderer(const sim::World& world, int width, int height)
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
  mjv_defaultScene(&impl_->scene);
  mjv_defaultCamera(&impl_->camera);
  mjv_defaultOption(&impl_->option);
  mjr_defaultContext(&impl_->context);
  mjv_makeScene(m, &impl_->scene, 4000);
  impl_->scene_made = true;
  mjr_makeContext(m, &impl_->context, height >= 600 ? mjFONTSCALE_200 : mjFONTSCALE_150);
  impl_->context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("MuJoCo could not select its off-screen buffer");
  }
}

OffscreenRenderer::~OffscreenRenderer() {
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
  const mjModel* m = world.model();
  OSMesaMakeCurrent(impl_->gl, impl_->gl_buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height);
  mjv_updateScene(m, const_cast<mjData*>(world.data()), &impl_->option, nullptr, cam, mjCAT_ALL,
                  &impl_->scene);
  Decorate(m, &impl_->scene, decorations);
  impl_->scene.flags[mjRND_SHADOW] = impl_->shadows ? 1 : 0;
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

namespace {

// The camera's axes for a view: forward, right and up (MuJoCo's free camera).
struct Axes {
  std::array<double, 3> forward, right, up;
};

Axes AxesOf(double azimuth, double elevation) {
  const double a = azimuth * M_PI / 180.0, e = elevation * M_PI / 180.0;
  Axes x;
  x.forward = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  x.up = {-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)};
  x.right = {x.forward[1] * x.up[2] - x.forward[2] * x.up[1], x.forward[2] * x.up[0] - x.forward[0] * x.up[2],
             x.forward[0] * x.up[1] - x.forward[1] * x.up[0]};
  return x;
}

double Dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

std::array<double, 2> Project(const FreeView& view, const std::array<double, 3>& point, double fovy, double aspect,
                              bool* in_front) {
  const Axes x = AxesOf(view.azimuth, view.elevation);
  const std::array<double, 3> q = {point[0] - view.lookat[0], point[1] - view.lookat[1], point[2] - view.lookat[2]};
  const double depth = view.distance + Dot(q, x.forward);
  if (in_front != nullptr) *in_front = depth > 1e-6;
  const double ty = std::tan(0.5 * fovy * M_PI / 180.0), tx = ty * aspect;
  const double d = std::max(depth, 1e-6);
  return {Dot(q, x.right) / (d * tx), Dot(q, x.up) / (d * ty)};
}

namespace {

// The distance from `c` along -forward at which every point lies inside the picture's
// half-extents tx, ty (tangents of the half fields of view, less the margin).
double FitDistance(const std::vector<std::array<double, 3>>& points, const std::array<double, 3>& c, const Axes& x,
                   double tx, double ty, double pad) {
  double distance = 0.3;
  for (const auto& p : points) {
    const std::array<double, 3> q = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    const double z = Dot(q, x.forward);
    distance = std::max({distance, (std::abs(Dot(q, x.right)) + pad) / tx - z + pad,
                         (std::abs(Dot(q, x.up)) + pad) / ty - z + pad});
  }
  return distance;
}

}  // namespace

FreeView FrameView(const std::vector<std::array<double, 3>>& points, double azimuth, double elevation, double fovy,
                   double aspect, double margin, double pad) {
  FreeView v;
  v.azimuth = azimuth;
  v.elevation = elevation;
  if (points.empty()) return v;
  const Axes x = AxesOf(azimuth, elevation);
  const double half_y = std::tan(0.5 * fovy * M_PI / 180.0), half_x = half_y * aspect;
  const double ty = half_y * (1.0 - margin), tx = half_x * (1.0 - margin);
  std::array<double, 3> c = {0, 0, 0};
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(points.size());
  }
  // centre the points' projected extent, then fit the distance; a few rounds, since the
  // perspective moves the extent as the camera moves
  for (int round = 0; round < 4; ++round) {
    v.lookat = c;
    v.distance = FitDistance(points, c, x, tx, ty, pad);
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const auto& p : points) {
      const std::array<double, 2> s = Project(v, p, fovy, aspect);
      lo_x = std::min(lo_x, s[0]);
      hi_x = std::max(hi_x, s[0]);
      lo_y = std::min(lo_y, s[1]);
      hi_y = std::max(hi_y, s[1]);
    }
    const double mx = 0.5 * (lo_x + hi_x) * half_x * v.distance, my = 0.5 * (lo_y + hi_y) * half_y * v.distance;
    for (int k = 0; k < 3; ++k) c[k] += mx * x.right[k] + my * x.up[k];
  }
  v.lookat = c;
  v.distance = FitDistance(points, c, x, tx, ty, pad);
  return v;
}

FreeView BlendViews(const FreeView& a, const FreeView& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double s = t * t * (3.0 - 2.0 * t);  // smoothstep: still at both ends
  FreeView v;
  for (int k = 0; k < 3; ++k) v.lookat[k] = a.lookat[k] + s * (b.lookat[k] - a.lookat[k]);
  v.distance = a.distance + s * (b.distance - a.distance);
  v.azimuth = a.azimuth + s * (b.azimuth - a.azimuth);
  v.elevation = a.elevation + s * (b.elevation - a.elevation);
  return v;
}

Image OffscreenRenderer::RenderFromAbove(const sim::World& world, const TopView& view, const Decorations& decorations) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = view.center[k];
  cam.distance = view.height;
  cam.elevation = -90.0;
  cam.azimuth = 90.0;  // +x to the right in the picture, +y up
  return Draw(world, &cam, decorations);
}

void WritePng(const Image& image, const std::string& path, int level) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    std::remove(path.c_str());
    throw InputError({InputProblem{path, 0, 0, "cannot encode PNG"}});
  }
  png_init_io(png, f);
  png_set_compression_level(png, std::clamp(level, 1, 9));
  // at the fast levels one cheap filter instead of trying all five on every row
  if (level <= 2) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.At(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    std::remove(path.c_str());
    throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  }
}

Image ContactSheet(const std::vector<Image>& images, int columns, int scale) {
  Image sheet;
  if (images.empty()) return sheet;
  const int w = images[0].width / scale, h = images[0].height / scale;
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  const int cols = std::min(columns, static_cast<int>(images.size()));
  sheet.width = cols * w;
  sheet.height = rows * h;
  sheet.rgb.assign(static_cast<size_t>(sheet.width) * sheet.height * 3, 255);
  for (size_t i = 0; i < images.size(); ++i) {
    const int ox = static_cast<int>(i % columns) * w, oy = static_cast<int>(i / columns) * h;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        // box filter over the scale x scale block
        int sum[3] = {0, 0, 0};
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx) {
            const uint8_t* p = images[i].At(x * scale + dx, y * scale + dy);
            for (int c = 0; c < 3; ++c) sum[c] += p[c];
          }
        }
        uint8_t* q = &sheet.rgb[3 * (static_cast<size_t>(oy + y) * sheet.width + ox + x)];
        for (int c = 0; c < 3; ++c) q[c] = static_cast<uint8_t>(sum[c] / (scale * scale));
      }
    }
  }
  return sheet;
}

}  // namespace qtree::render
