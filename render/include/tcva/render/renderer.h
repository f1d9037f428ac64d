#pragma once
// Renderer: draws a World from the buggy's camera, headless, through EGL on
// Mesa (llvmpipe on machines without a GPU). No X server is needed.
//
// llvmpipe's cost here is geometry, so the renderer draws only what the
// camera can see: terrain is cut into chunks, chunks outside the view frustum
// or beyond the fog are skipped, far chunks use coarser meshes (with skirts
// hiding the seams), and obstacles and scenery are instanced and culled.
// It also shades every fragment that passes the depth test, so it draws
// terrain chunks nearest first, then the objects with their back faces culled
// (unless the camera is inside one), then the sky, only where nothing else is.
//
// Nothing on the ground depends on the scenery: no shadows, no ambient
// occlusion, and fog of one constant colour (docs/design.md: a scenery cue
// leaking onto the ground would defeat the generalisation tests).
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "tcva/render/camera.h"
#include "tcva/schema/spec.h"
#include "tcva/worldgen/world.h"

namespace tcva::render {

struct RenderConfig {
  double fog_start = 30, fog_end = 80;   // [m]; nothing is drawn beyond fog_end
  std::array<double, 3> sun_direction{0.45, 0.30, 0.84};  // towards the sun (normalised)
  double ambient = 0.50, diffuse = 0.60;
  int chunk_cells = 32;                  // terrain chunk side in grid cells
  std::vector<double> lod_distances{2, 6, 14, 30};  // beyond each, the mesh step doubles
  int anisotropy = 1;                    // ground texture anisotropic filtering (1 = off)
  int threads = 0;                       // llvmpipe threads (LP_NUM_THREADS); 0 = render in the calling thread
  template <class V>
  void visit(V& v) {
    v("fog_start", fog_start, "distance where fog begins [m]", schema::Spec().min(0));
    v("fog_end", fog_end, "distance of full fog; nothing is drawn beyond [m]", schema::Spec().above(0));
    v("sun_direction", sun_direction, "direction towards the sun", schema::Spec().range(-1, 1));
    v("ambient", ambient, "ambient light", schema::Spec().range(0, 2));
    v("diffuse", diffuse, "sun light", schema::Spec().range(0, 2));
    v("chunk_cells", chunk_cells, "terrain chunk side in grid cells (power of two)", schema::Spec().range(8, 256));
    v("lod_distances", lod_distances, "distances at which terrain meshes coarsen [m]", schema::Spec().min(0));
    v("anisotropy", anisotropy, "anisotropic filtering of ground textures, 1 = off", schema::Spec().range(1, 16));
    v("threads", threads, "llvmpipe rasteriser threads; 0 renders in the calling thread (fastest at small sizes)",
      schema::Spec().range(0, 64));
  }
};

// an RGB image, rows top to bottom, 3 bytes per pixel
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* pixel(int u, int v) const { return &rgb[(static_cast<std::size_t>(v) * width + u) * 3]; }
};

// an unlit sphere drawn on top of everything (projection checks, overlays)
struct Marker {
  Eigen::Vector3d position;
  double radius = 0.05;
  std::array<double, 3> color{1, 0, 0};
};

struct FrameStats {
  int chunks_drawn = 0;
  long triangles = 0;
  int object_groups = 0;  // chunks of baked obstacles and scenery drawn
  bool back_faces_culled = false;  // objects' back faces (off when the camera is inside one)
};

class Renderer {
 public:
  Renderer(const worldgen::World& world, const CameraConfig& camera, const RenderConfig& config = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const Camera& camera() const;
  // the view of the mounted camera when the robot is at T_world_robot
  Image render(const Eigen::Isometry3d& T_world_robot);
  // the same into a caller's buffer (width*height*3 bytes), no allocation
  void render_into(const Eigen::Isometry3d& T_world_robot, std::uint8_t* rgb);
  void set_markers(std::vector<Marker> markers);
  const FrameStats& last_frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcva::render
