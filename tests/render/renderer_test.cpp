#include "tcva/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_worlds.h"

namespace tcva::render {
namespace {

using tcva::testing::make_class;
using tcva::testing::TestWorld;

constexpr double kDeg = 3.14159265358979323846 / 180;

worldgen::TerrainClass grey_class(const std::string& name, worldgen::Pattern pattern, double scale, double contrast) {
  worldgen::TerrainClass c = make_class(name, 0.9);
  c.appearance.color = {0.40, 0.40, 0.40};
  c.appearance.pattern = pattern;
  c.appearance.scale = scale;
  c.appearance.contrast = contrast;
  return c;
}

Eigen::Isometry3d robot_pose(double x, double y, double z, double yaw, double pitch = 0, double roll = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// centroid of the red marker pixels, in the pixel convention of Camera (centre of column i at i + 0.5)
bool red_centroid(const Image& img, double& u, double& v, int& count) {
  double su = 0, sv = 0;
  count = 0;
  for (int r = 0; r < img.height; ++r)
    for (int c = 0; c < img.width; ++c) {
      const auto* p = img.pixel(c, r);
      if (p[0] > 200 && p[1] < 80 && p[2] < 80) {
        su += c + 0.5;
        sv += r + 0.5;
        ++count;
      }
    }
  if (count == 0) return false;
  u = su / count;
  v = sv / count;
  return true;
}

class ProjectionTest : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(ProjectionTest, MarkersOnTheGroundLandWithinOnePixelOfKRtX) {
  TestWorld tw;
  tw.classes = {grey_class("ground", worldgen::Pattern::noise, 1.0, 0.2)};
  worldgen::World world = tw.build();
  CameraConfig cam;
  cam.width = GetParam().first;
  cam.height = GetParam().second;
  cam.hfov_deg = 80;
  cam.mount.pitch_deg = 11;
  cam.mount.yaw_deg = 4;
  cam.mount.roll_deg = 2;
  cam.mount.x = 0.2;
  cam.mount.y = 0.03;
  cam.mount.z = 0.3;
  Renderer renderer(world, cam);
  const Camera& camera = renderer.camera();
  // a robot pose that is not level, somewhere in the world
  Eigen::Isometry3d T = robot_pose(1.0, -2.0, 0.2, 25 * kDeg, -3 * kDeg, 2 * kDeg);
  const double pixel_radius = 3.0;  // marker size on screen, keeps the centroid well defined
  int checked = 0;
  for (double fwd : {2.5, 4.0, 7.0, 11.0})
    for (double side : {-2.0, 0.0, 1.5}) {
      Eigen::Vector3d p_robot(fwd, side, 0);
      Eigen::Vector3d p_world = T * p_robot;
      p_world.z() = world.height_at(p_world.x(), p_world.y());
      auto uv = camera.project_world(T, p_world);
      ASSERT_TRUE(uv.has_value());
      if (uv->x() < 4 || uv->y() < 4 || uv->x() > cam.width - 4 || uv->y() > cam.height - 4) continue;
      double depth = ((T * camera.T_robot_camera()).inverse() * p_world).z();
      Marker m;
      m.position = p_world;
      m.radius = pixel_radius * depth / camera.K()(0, 0);
      renderer.set_markers({m});
      Image img = renderer.render(T);
      double u = 0, v = 0;
      int n = 0;
      ASSERT_TRUE(red_centroid(img, u, v, n)) << "marker at " << p_world.transpose() << " not visible";
      EXPECT_NEAR(u, uv->x(), 1.0) << "marker " << fwd << "," << side << " (" << n << " px)";
      EXPECT_NEAR(v, uv->y(), 1.0) << "marker " << fwd << "," << side << " (" << n << " px)";
      ++checked;
    }
  EXPECT_GE(checked, 6);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, ProjectionTest,
                         ::testing::Values(std::make_pair(96, 72), std::make_pair(320, 240)));

TEST(Camera, IntrinsicsFollowTheFieldOfView) {
  CameraConfig cfg;
  cfg.width = 96;
  cfg.height = 72;
  cfg.hfov_deg = 90;
  Camera cam(cfg);
  EXPECT_NEAR(cam.K()(0, 0), 48.0, 1e-12);
  EXPECT_NEAR(cam.K()(1, 1), 48.0, 1e-12);
  EXPECT_NEAR(cam.K()(0, 2), 48.0, 1e-12);
  EXPECT_NEAR(cam.K()(1, 2), 36.0, 1e-12);
  // a point straight ahead on the optical axis projects to the principal point
  Eigen::Vector3d ahead = cam.T_robot_camera() * Eigen::Vector3d(0, 0, 5);
  auto uv = cam.project(ahead);
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 48.0, 1e-9);
  EXPECT_NEAR(uv->y(), 36.0, 1e-9);
  // a point behind the camera does not project
  EXPECT_FALSE(cam.project(Eigen::Vector3d(-5, 0, 0)).has_value());
  // with a downward pitch, the ground ahead is below the image centre
  // (ground 0.85 m below the camera at 2.8 m is 17 degrees down, below the 10-degree axis)
  auto ground = cam.project(Eigen::Vector3d(3, 0, -0.6));
  ASSERT_TRUE(ground);
  EXPECT_GT(ground->y(), 36.0);
}

double mean(const Image& img) {
  double s = 0;
  for (auto b : img.rgb) s += b;
  return s / img.rgb.size();
}

// mean absolute difference between horizontally adjacent pixels: texture energy
double texture_energy(const Image& img, int row_from) {
  double s = 0;
  int n = 0;
  for (int r = row_from; r < img.height; ++r)
    for (int c = 1; c < img.width; ++c) {
      s += std::abs(int(img.pixel(c, r)[1]) - int(img.pixel(c - 1, r)[1]));
      ++n;
    }
  return s / n;
}

TEST(Renderer, ClassesDifferVisiblyButNotByMeanColour) {
  auto view = [](const worldgen::TerrainClass& c) {
    TestWorld tw;
    tw.classes = {c};
    worldgen::World world = tw.build();
    Renderer renderer(world, CameraConfig{});
    return renderer.render(robot_pose(0, 0, 0.3, 0));
  };
  Image smooth = view(grey_class("smooth", worldgen::Pattern::noise, 1.5, 0.15));
  Image rough = view(grey_class("rough", worldgen::Pattern::cobble, 0.35, 0.45));
  ASSERT_EQ(smooth.rgb.size(), rough.rgb.size());
  double diff = 0;
  for (std::size_t k = 0; k < smooth.rgb.size(); ++k) diff += std::abs(int(smooth.rgb[k]) - int(rough.rgb[k]));
  diff /= smooth.rgb.size();
  EXPECT_GT(diff, 4.0) << "the two classes must look different";
  // the lower half of the image is ground
  EXPECT_GT(texture_energy(rough, 40), 2.0 * texture_energy(smooth, 40));
  EXPECT_NEAR(mean(smooth), mean(rough), 8.0) << "classes should not differ by mean colour alone";
}

TEST(Renderer, SamePoseGivesIdenticalBytes) {
  TestWorld tw;
  tw.classes = {grey_class("a", worldgen::Pattern::speckle, 0.4, 0.4)};
  worldgen::Obstacle tree;
  tree.x = 6;
  tree.y = 1;
  tree.canopy_radius = 1.5;
  tw.obstacles = {tree};
  worldgen::World world = tw.build();
  Renderer renderer(world, CameraConfig{});
  Image a = renderer.render(robot_pose(0, 0, 0.3, 0.1));
  Image b = renderer.render(robot_pose(3, 3, 0.3, 2.0));
  Image c = renderer.render(robot_pose(0, 0, 0.3, 0.1));
  EXPECT_EQ(a.rgb, c.rgb);
  EXPECT_NE(a.rgb, b.rgb);
}

// the view from (0, 0, 0.3) along +x of a plain world with an obstacle, and without it
struct Views {
  Image with, without;
  bool culled = false;  // the obstacle's back faces were culled (FrameStats)
};
Views with_and_without(const worldgen::Obstacle& obstacle, const CameraConfig& cam) {
  TestWorld tw;
  tw.classes = {grey_class("a", worldgen::Pattern::noise, 1.0, 0.1)};
  tw.obstacles = {obstacle};
  const worldgen::World with = tw.build();
  tw.obstacles.clear();
  const worldgen::World without = tw.build();
  Renderer a(with, cam), b(without, cam);
  Views v{a.render(robot_pose(0, 0, 0.3, 0)), b.render(robot_pose(0, 0, 0.3, 0))};
  v.culled = a.last_frame().back_faces_culled;
  return v;
}

// an obstacle at (x, 0)
worldgen::Obstacle obstacle(worldgen::ObstacleKind kind, double x, double radius, double height, double canopy_radius = 0) {
  worldgen::Obstacle o;
  o.kind = kind;
  o.x = x;
  o.y = 0;
  o.radius = radius;
  o.height = height;
  o.canopy_radius = canopy_radius;
  return o;
}

TEST(Renderer, ObstaclesAppearWhereTheyStand) {
  const worldgen::Obstacle rock = obstacle(worldgen::ObstacleKind::rock, 5, 0.6, 0.5);
  CameraConfig cam;
  const Views views = with_and_without(rock, cam);
  const Image &ia = views.with, &ib = views.without;
  // the rock covers the centre column of the image around the horizon, not the corners
  auto differs = [&](int u, int v) {
    const auto *p = ia.pixel(u, v), *q = ib.pixel(u, v);
    return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 10;
  };
  Camera camera(cam);
  auto uv = camera.project(Eigen::Vector3d(4.6, 0, 0.1));
  ASSERT_TRUE(uv);
  EXPECT_TRUE(differs(static_cast<int>(uv->x()), static_cast<int>(uv->y())));
  EXPECT_FALSE(differs(2, 70));
  EXPECT_FALSE(differs(93, 70));
}

// the renderer draws near things first, culls back faces and draws the sky last;
// what shows must be what a painter's order would show
TEST(Renderer, SkyFillsOnlyWhatNothingCovers) {
  const worldgen::Obstacle tree = obstacle(worldgen::ObstacleKind::tree, 6, 0.3, 1.5, 1.5);
  CameraConfig cam;
  const Views views = with_and_without(tree, cam);
  const Image &ia = views.with, &ib = views.without;
  // the sky's top corners: blue, not the black of the cleared frame, alike in both
  for (int u : {0, 95}) {
    const auto* p = ib.pixel(u, 0);
    EXPECT_GT(p[2], p[0] + 20) << "the sky must be drawn where nothing is";
    EXPECT_EQ(ia.pixel(u, 0)[2], p[2]);
  }
  // the crown stands against the sky: its pixel is the crown's green, not the sky's blue
  Camera camera(cam);
  auto uv = camera.project(Eigen::Vector3d(6, 0, 2.1));
  ASSERT_TRUE(uv);
  const auto* crown = ia.pixel(static_cast<int>(uv->x()), static_cast<int>(uv->y()));
  const auto* sky = ib.pixel(static_cast<int>(uv->x()), static_cast<int>(uv->y()));
  EXPECT_GT(sky[2], sky[1]) << "without the tree this pixel is sky";
  EXPECT_GT(crown[1], crown[2]) << "the crown must hide the sky behind it";
  EXPECT_TRUE(views.culled);
}

TEST(Renderer, FromInsideABushTheCameraSeesTheBush) {
  TestWorld tw;
  tw.classes = {grey_class("a", worldgen::Pattern::noise, 1.0, 0.1)};
  worldgen::SceneryObject bush;
  bush.kind = worldgen::SceneryKind::foliage;
  bush.x = 0.5;
  bush.rx = bush.ry = 1.5;
  bush.rz = 1.2;
  tw.scenery = {bush};
  worldgen::World world = tw.build();
  Renderer renderer(world, CameraConfig{});
  Image inside = renderer.render(robot_pose(0, 0, 0.3, 0));
  EXPECT_FALSE(renderer.last_frame().back_faces_culled);
  // above the horizon every pixel is the bush's inside (foliage green), below
  // it the ground the bush stands on shows; nowhere is there sky
  int green_above = 0, sky = 0;
  for (int v = 0; v < inside.height; ++v)
    for (int u = 0; u < inside.width; ++u) {
      const auto* p = inside.pixel(u, v);
      green_above += v < inside.height / 4 && p[1] > p[0] + 10 && p[1] > p[2] + 10;
      sky += p[2] > p[0] + 20;
    }
  EXPECT_EQ(green_above, inside.width * (inside.height / 4));
  EXPECT_EQ(sky, 0);
  Image outside = renderer.render(robot_pose(-6, 0, 0.3, 0));
  EXPECT_TRUE(renderer.last_frame().back_faces_culled);
  EXPECT_NE(outside.rgb, inside.rgb);
}

}  // namespace
}  // namespace tcva::render
