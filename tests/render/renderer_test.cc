// Tests for renderer.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace qtree::render {
namespace {

using qtree::testing::DataPath;
using qtree::testing::TempDir;

// Pixel (column, row from the top) where a world point projects in a fixed camera.
std::pair<int, int> Project(const sim::World& world, const std::string& camera, int width,
                            int height, const std::array<double, 3>& p) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int c = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  const double* pos = d->cam_xpos + 3 * c;
  const double* R = d->cam_xmat + 9 * c;  // columns: right, up, backward
  double rel[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
  double xc = 0, yc = 0, zc = 0;
  for (int k = 0; k < 3; ++k) {
    xc += rel[k] * R[3 * k + 0];
    yc += rel[k] * R[3 * k + 1];
    zc += rel[k] * R[3 * k + 2];
  }
  const double f = 0.5 * height / std::tan(0.5 * m->cam_fovy[c] * M_PI / 180.0);
  return {static_cast<int>(0.5 * width + f * xc / -zc), static_cast<int>(0.5 * height - f * yc / -zc)};
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class RenderScene : public ::testing::Test {
 protected:
  RenderScene() : scene_(scene::LoadScene(DataPath("scenes/scenario1.yaml"))), world_(scene_) {}
  scene::SceneSpec scene_;
  sim::World world_;
};

TEST_F(RenderScene, TheTargetShowsInItsColourWhereItProjects) {
  OffscreenRenderer renderer(world_, 320, 240);
  const Image image = renderer.Render(world_, "front");
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  // not blank
  int distinct = 0;
  for (size_t i = 3; i < image.rgb.size(); i += 3) distinct += image.rgb[i] != image.rgb[0];
  EXPECT_GT(distinct, 1000);
  // the target (green) where its upper half projects; a flipped image would show it elsewhere
  const auto c = scene_.RestingCenter(scene_.target);
  const auto [u, v] = Project(world_, "front", 320, 240, {c[0], c[1], c[2] + 0.03});
  ASSERT_GE(u, 0);
  ASSERT_LT(v, 240);
  const uint8_t* px = image.At(u, v);
  EXPECT_GT(px[1], px[0] + 40) << "rgb " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]);
  EXPECT_GT(px[1], px[2] + 40);
  // and an obstacle (red) where O4, beside the target on the camera's side, projects
  const auto o1 = scene_.RestingCenter(*scene_.Find("O4"));
  const auto [u1, v1] = Project(world_, "front", 320, 240, {o1[0], o1[1], o1[2] + 0.03});
  const uint8_t* red = image.At(u1, v1);
  EXPECT_GT(red[0], red[1] + 40);
  // top of the image is up: the light blue sky in the top rows, not in the bottom ones (floor
  // and table)
  auto blueness = [&](int y0, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < image.width; ++x) sum += image.At(x, y)[2] - image.At(x, y)[0];
    }
    return sum / ((y1 - y0) * image.width);
  };
  auto brightness = [&](int y0, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < image.width; ++x) sum += image.At(x, y)[0] + image.At(x, y)[1] + image.At(x, y)[2];
    }
    return sum / ((y1 - y0) * image.width * 3.0);
  };
  EXPECT_GT(blueness(0, 8), 15.0);
  EXPECT_GT(brightness(0, 8), 150.0);
  EXPECT_LT(blueness(232, 240), 5.0);
}

// A free view framed on points holds them inside the picture with the margin, and the picture
// agrees: the target, moved to the far side of the table, is drawn where Project puts it.
TEST_F(RenderScene, AFramedViewHoldsItsPointsAndDrawsThemWhereProjectSays) {
  const double fovy = world_.model()->vis.global.fovy, aspect = 320.0 / 240.0;
  const std::vector<std::array<double, 3>> points = {{0.0, 0.0, 0.8}, {0.3, 0.6, 0.75}, {0.74, -0.4, 0.9},
                                                     {0.2, -0.7, 1.2}};
  for (double azimuth : {-40.0, 30.0, 150.0}) {
    const FreeView v = FrameView(points, azimuth, -35.0, fovy, aspect, 0.2);
    double widest = 0.0;
    for (const auto& p : points) {
      bool in_front = false;
      const std::array<double, 2> s = Project(v, p, fovy, aspect, &in_front);
      EXPECT_TRUE(in_front);
      EXPECT_LE(std::abs(s[0]), 0.8 + 1e-6) << azimuth;
      EXPECT_LE(std::abs(s[1]), 0.8 + 1e-6) << azimuth;
      widest = std::max({widest, std::abs(s[0]), std::abs(s[1])});
    }
    EXPECT_GT(widest, 0.7) << "framed, not merely far away";
  }
  // the target placed far to the left, out of the scene camera's picture
  const auto c = scene_.RestingCenter(scene_.target);
  world_.PlaceBody(scene_.target.name, {0.35, 0.62, c[2]});
  const std::array<double, 3> at = {0.35, 0.62, c[2] + 0.03};
  const FreeView v = FrameView({at, {0.0, 0.0, 0.9}}, -40.0, -30.0, fovy, aspect, 0.2, 0.08);
  OffscreenRenderer renderer(world_, 320, 240);
  const Image image = renderer.Render(world_, v);
  const std::array<double, 2> s = Project(v, at, fovy, aspect);
  const int u = static_cast<int>((0.5 + 0.5 * s[0]) * 320), y = static_cast<int>((0.5 - 0.5 * s[1]) * 240);
  ASSERT_TRUE(u >= 0 && u < 320 && y >= 0 && y < 240);
  const uint8_t* px = image.At(u, y);
  EXPECT_GT(px[1], px[0] + 40) << "rgb " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]);
  EXPECT_GT(px[1], px[2] + 40);
}

TEST_F(RenderScene, SameStateGivesIdenticalPngBytes) {
  const std::string dir = TempDir("png");
  {
    OffscreenRenderer renderer(world_, 160, 120);
    WritePng(renderer.Render(world_, "front"), dir + "/a.png");
  }
  OffscreenRenderer renderer(world_, 160, 120);
  WritePng(renderer.Render(world_, "front"), dir + "/b.png");
  const std::string a = Slurp(dir + "/a.png"), b = Slurp(dir + "/b.png");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.substr(1, 3), "PNG");
}

TEST_F(RenderScene, RefusesBadRequests) {
  EXPECT_THROW(OffscreenRenderer(world_, 4000, 100), RenderError);  // beyond the buffer
  OffscreenRenderer renderer(world_, 64, 48);
  EXPECT_THROW(renderer.Render(world_, "no_such_camera"), RenderError);
  EXPECT_THROW(WritePng(renderer.Render(world_, ""), "/nonexistent/dir/x.png"), InputError);
}

TEST(ContactSheet, TilesAndScales) {
  Image a{4, 2, std::vector<uint8_t>(4 * 2 * 3, 10)}, b{4, 2, std::vector<uint8_t>(4 * 2 * 3, 200)};
  const Image s = ContactSheet({a, b, a}, 2, 2);
  EXPECT_EQ(s.width, 4);
  EXPECT_EQ(s.height, 2);
  EXPECT_EQ(s.At(0, 0)[0], 10);
  EXPECT_EQ(s.At(2, 0)[0], 200);
  EXPECT_EQ(s.At(0, 1)[0], 10);
  EXPECT_EQ(s.At(3, 1)[0], 255);  // empty cell
}

}  // namespace
}  // namespace qtree::render
