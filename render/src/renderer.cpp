#define GL_GLEXT_PROTOTYPES 1
#include "tcva/render/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "egl_context.h"
#include "ground_texture.h"
#include "shaders.h"
#include "tcva/base/error.h"

namespace tcva::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

// throws with the driver's log when a shader or program failed
template <class GetStatus, class GetLog>
void check(GLuint object, GLenum status, GetStatus get_status, GetLog get_log, const char* what) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  char log[4096];
  get_log(object, sizeof log, nullptr, log);
  throw std::runtime_error(std::string(what) + log);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to);

// compiles a shader; fragment shaders get the shared lighting in place of SHADING
GLuint compile(GLenum kind, const char* src) {
  std::string text = replace_all(src, "SHADING", shaders::kShading);
  const char* p = text.c_str();
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  check(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, "GLSL compile error: ");
  return s;
}

GLuint link_program(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, vs), b = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, a);
  glAttachShader(p, b);
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(b);
  check(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, "GLSL link error: ");
  return p;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

struct Vertex {
  float p[3];
  float n[3];
};

// a unit mesh: sphere (radius 1) or cylinder (radius 1, z in [-1, 1])
struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
};

MeshData make_sphere(int rings, int segments) {
  MeshData m;
  for (int r = 0; r <= rings; ++r) {
    double th = kPi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      double ph = 2 * kPi * s / segments;
      float x = static_cast<float>(std::sin(th) * std::cos(ph)), y = static_cast<float>(std::sin(th) * std::sin(ph)),
            z = static_cast<float>(std::cos(th));
      m.vertices.push_back({{x, y, z}, {x, y, z}});
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      std::uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

MeshData make_cylinder(int segments) {
  MeshData m;
  for (int s = 0; s <= segments; ++s) {
    double ph = 2 * kPi * s / segments;
    float x = static_cast<float>(std::cos(ph)), y = static_cast<float>(std::sin(ph));
    m.vertices.push_back({{x, y, -1}, {x, y, 0}});
    m.vertices.push_back({{x, y, 1}, {x, y, 0}});
  }
  for (int s = 0; s < segments; ++s) {
    std::uint32_t a = 2 * s;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  return m;
}


// a static object before baking: a scaled unit sphere or cylinder
struct Instance {
  float model[12];  // rows of the 3x4 model matrix
  float tint[4];
  Eigen::Vector3d centre;
  bool sphere;      // else cylinder
};

// a vertex of the baked static objects
struct ObjectVertex {
  float p[3];
  float n[3];
  float tint[4];
  float local[3];
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0, instance_vbo = 0;
  GLsizei index_count = 0;
  long triangles = 0;
};

struct Chunk {
  Eigen::Vector3d lo, hi;                  // bounding box
  std::vector<GLsizei> offsets, counts;    // per LOD, into the terrain index buffer (bytes, indices)
};

std::array<float, 3> to3(const std::array<double, 3>& a) {
  return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}

}  // namespace

struct Renderer::Impl {
  const worldgen::World& world;
  Camera camera;
  RenderConfig config;
  EglContext egl;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;
  GLuint sky_program = 0, terrain_program = 0, object_program = 0, static_program = 0, sky_vao = 0;
  // static objects baked per chunk, three levels of detail
  GLuint objects_vao = 0, objects_vbo = 0, objects_ibo = 0;
  std::vector<Chunk> object_groups;
  GLuint terrain_vao = 0, terrain_vbo = 0, terrain_ibo = 0, class_texture = 0, pattern_texture = 0;
  std::vector<Chunk> chunks;
  GpuMesh marker_mesh;  // instanced unit sphere for markers
  std::vector<Instance> instances;
  std::vector<Marker> markers;
  FrameStats stats;
  // per-frame scratch
  std::vector<const GLvoid*> draw_offsets;
  std::vector<GLsizei> draw_counts;
  std::vector<std::pair<double, const Chunk*>> visible;  // chunks in view and their distances

  Impl(const worldgen::World& w, const CameraConfig& cam, const RenderConfig& cfg)
      : world(w), camera(cam), config(cfg), egl(cfg.threads) {
    if (world.classes().size() > 16) throw Error("the renderer supports at most 16 terrain classes");
    int c = config.chunk_cells;
    if (c & (c - 1)) throw Error("render.chunk_cells must be a power of two, is " + std::to_string(c));
    make_framebuffer();
    sky_program = link_program(shaders::kSkyVertex, shaders::kSkyFragment);
    std::string terrain_fs = replace_all(shaders::kTerrainFragment, "FEATURES_PER_TILE", std::to_string(kFeaturesPerTile) + ".0");
    terrain_program = link_program(shaders::kTerrainVertex, terrain_fs.c_str());
    object_program = link_program(shaders::kObjectVertex, shaders::kObjectFragment);
    static_program = link_program(shaders::kStaticVertex, shaders::kObjectFragment);
    glGenVertexArrays(1, &sky_vao);
    build_terrain();
    marker_mesh = upload_mesh(make_sphere(10, 16));
    build_instances();
    bake_objects();
  }

  ~Impl() {
    egl.make_current();
    glDeleteBuffers(1, &marker_mesh.vbo);
    glDeleteBuffers(1, &marker_mesh.ibo);
    glDeleteBuffers(1, &marker_mesh.instance_vbo);
    glDeleteVertexArrays(1, &marker_mesh.vao);
    glDeleteBuffers(1, &objects_vbo);
    glDeleteBuffers(1, &objects_ibo);
    glDeleteVertexArrays(1, &objects_vao);
    glDeleteProgram(static_program);
    glDeleteBuffers(1, &terrain_vbo);
    glDeleteBuffers(1, &terrain_ibo);
    glDeleteVertexArrays(1, &terrain_vao);
    glDeleteVertexArrays(1, &sky_vao);
    glDeleteTextures(1, &class_texture);
    glDeleteTextures(1, &pattern_texture);
    glDeleteProgram(sky_program);
    glDeleteProgram(terrain_program);
    glDeleteProgram(object_program);
    glDeleteRenderbuffers(1, &color_rb);
    glDeleteRenderbuffers(1, &depth_rb);
    glDeleteFramebuffers(1, &fbo);
  }

  void make_framebuffer() {
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, camera.width(), camera.height());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, camera.width(), camera.height());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL framebuffer incomplete");
  }

  // terrain: chunks of chunk_cells, one mesh per LOD (step 1, 2, 4, ...) with skirts
  void build_terrain() {
    std::vector<Vertex> verts;
    std::vector<std::uint32_t> idx;
    terrain_mesh(verts, idx);
    upload_terrain(verts, idx);
    make_class_texture();
    make_pattern_textures();
  }

  // the terrain as chunks of chunk_cells, each at every level of detail (a
  // vertex every 2^lod cells, skirts below the coarser levels), into verts and idx
  void terrain_mesh(std::vector<Vertex>& verts, std::vector<std::uint32_t>& idx) {
    const auto& g = world.grid();
    const auto& h = world.heights();
    const int C = config.chunk_cells;
    const int lods = static_cast<int>(config.lod_distances.size()) + 1;
    auto normal = [&](int i, int j) {
      int i0 = std::max(0, i - 1), i1 = std::min(g.nx - 1, i + 1), j0 = std::max(0, j - 1), j1 = std::min(g.ny - 1, j + 1);
      double dx = (h[g.index(i1, j)] - h[g.index(i0, j)]) / ((i1 - i0) * g.cell);
      double dy = (h[g.index(i, j1)] - h[g.index(i, j0)]) / ((j1 - j0) * g.cell);
      Eigen::Vector3d n(-dx, -dy, 1);
      return n.normalized();
    };
    for (int cj = 0; cj < g.ny - 1; cj += C)
      for (int ci = 0; ci < g.nx - 1; ci += C) {
        Chunk ch;
        int i_end = std::min(ci + C, g.nx - 1), j_end = std::min(cj + C, g.ny - 1);
        double zlo = 1e30, zhi = -1e30;
        for (int j = cj; j <= j_end; ++j)
          for (int i = ci; i <= i_end; ++i) {
            zlo = std::min(zlo, static_cast<double>(h[g.index(i, j)]));
            zhi = std::max(zhi, static_cast<double>(h[g.index(i, j)]));
          }
        for (int lod = 0; lod < lods; ++lod) {
          int step = std::min(1 << lod, C);
          // sample columns: every `step` cells, always including the chunk's last vertex
          std::vector<int> is, js;
          for (int i = ci; i < i_end; i += step) is.push_back(i);
          is.push_back(i_end);
          for (int j = cj; j < j_end; j += step) js.push_back(j);
          js.push_back(j_end);
          const auto base = static_cast<std::uint32_t>(verts.size());
          const int w = static_cast<int>(is.size());
          for (int j : js)
            for (int i : is) {
              Eigen::Vector3d n = normal(i, j);
              verts.push_back({{static_cast<float>(g.x0 + i * g.cell), static_cast<float>(g.y0 + j * g.cell), h[g.index(i, j)]},
                               {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())}});
            }
          const GLsizei start = static_cast<GLsizei>(idx.size());
          // the quad diagonal matches Bullet's heightfield: (i, j+1)-(i+1, j)
          for (int b = 0; b + 1 < static_cast<int>(js.size()); ++b)
            for (int a = 0; a + 1 < w; ++a) {
              std::uint32_t v00 = base + b * w + a, v10 = v00 + 1, v01 = v00 + w, v11 = v01 + 1;
              idx.insert(idx.end(), {v00, v01, v10, v10, v01, v11});
            }
          // skirts hide cracks between neighbours of different LOD
          if (lod > 0) {
            const double depth = step * g.cell;
            add_skirts(verts, idx, base, w, static_cast<int>(js.size()), depth);
            zlo = std::min(zlo, zhi - (zhi - zlo) - depth);
          }
          ch.offsets.push_back(static_cast<GLsizei>(start * sizeof(std::uint32_t)));
          ch.counts.push_back(static_cast<GLsizei>(idx.size()) - start);
        }
        ch.lo = Eigen::Vector3d(g.x0 + ci * g.cell, g.y0 + cj * g.cell, zlo);
        ch.hi = Eigen::Vector3d(g.x0 + i_end * g.cell, g.y0 + j_end * g.cell, zhi);
        chunks.push_back(std::move(ch));
      }
  }

  // skirts below a chunk's four edges at one level of detail: the grid of
  // w x hgt vertices from base, each edge dropped by depth
  void add_skirts(std::vector<Vertex>& verts, std::vector<std::uint32_t>& idx, std::uint32_t base, int w, int hgt, double depth) {
    auto edge = [&](std::vector<std::uint32_t> ring) {
      for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
        std::uint32_t a = ring[e], b = ring[e + 1];
        auto drop = [&](std::uint32_t v) {
          Vertex d = verts[v];
          d.p[2] -= static_cast<float>(depth);
          verts.push_back(d);
          return static_cast<std::uint32_t>(verts.size() - 1);
        };
        std::uint32_t a2 = drop(a), b2 = drop(b);
        idx.insert(idx.end(), {a, a2, b, b, a2, b2});
      }
    };
    std::vector<std::uint32_t> s, n2, wst, est;
    for (int a = 0; a < w; ++a) {
      s.push_back(base + a);
      n2.push_back(base + (hgt - 1) * w + a);
    }
    for (int b = 0; b < hgt; ++b) {
      wst.push_back(base + b * w);
      est.push_back(base + b * w + w - 1);
    }
    edge(s);
    edge(n2);
    edge(wst);
    edge(est);
  }

  // the mesh into the terrain's vertex array and buffers
  void upload_terrain(const std::vector<Vertex>& verts, const std::vector<std::uint32_t>& idx) {
    if (verts.size() > 0xffffffffu) throw std::runtime_error("terrain mesh too large");
    glGenVertexArrays(1, &terrain_vao);
    glBindVertexArray(terrain_vao);
    glGenBuffers(1, &terrain_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, terrain_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(Vertex)), verts.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &terrain_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, terrain_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(std::uint32_t)), idx.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);

  }

  void make_class_texture() {
    const auto& g = world.grid();
    // class ids, texel (i, j) = vertex (i, j)
    glGenTextures(1, &class_texture);
    glBindTexture(GL_TEXTURE_2D, class_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, g.nx, g.ny, 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, world.data().class_map.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  }

  void make_pattern_textures() {
    // one mipmapped, tiling pattern layer per class
    const auto& classes = world.classes();
    const GLsizei K = static_cast<GLsizei>(classes.size());
    glGenTextures(1, &pattern_texture);
    glBindTexture(GL_TEXTURE_2D_ARRAY, pattern_texture);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, kTextureSize, kTextureSize, K, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    for (GLsizei k = 0; k < K; ++k) {
      auto texels = bake_pattern(classes[k].appearance.pattern, static_cast<std::uint32_t>(k) * 7919u + 1);
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, k, kTextureSize, kTextureSize, 1, GL_RED, GL_UNSIGNED_BYTE, texels.data());
    }
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (config.anisotropy > 1)
      glTexParameterf(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(config.anisotropy));
  }

  GpuMesh upload_mesh(const MeshData& m) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(Vertex)), m.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(3 * sizeof(float)));
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(), GL_STATIC_DRAW);
    g.index_count = static_cast<GLsizei>(m.indices.size());
    g.triangles = g.index_count / 3;
    glGenBuffers(1, &g.instance_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
    for (int a = 0; a < 4; ++a) {
      glEnableVertexAttribArray(2 + a);
      glVertexAttribPointer(2 + a, 4, GL_FLOAT, GL_FALSE, 16 * sizeof(float), reinterpret_cast<void*>(a * 4 * sizeof(float)));
      glVertexAttribDivisor(2 + a, 1);
    }
    glBindVertexArray(0);
    return g;
  }

  void add_instance(const Eigen::Vector3d& centre, const Eigen::Vector3d& scale, const std::array<double, 3>& rgb,
                    double seed, bool sphere) {
    Instance in{};
    // rows of [diag(scale) | centre]
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) in.model[r * 4 + c] = r == c ? static_cast<float>(scale[r]) : 0.f;
      in.model[r * 4 + 3] = static_cast<float>(centre[r]);
    }
    for (int c = 0; c < 3; ++c) in.tint[c] = static_cast<float>(rgb[c]);
    in.tint[3] = static_cast<float>(seed);
    in.centre = centre;
    in.sphere = sphere;
    instances.push_back(in);
  }

  void build_instances() {
    auto shade = [](std::array<double, 3> c, double s) {
      for (auto& v : c) v *= 0.8 + 0.4 * s;
      return c;
    };
    const worldgen::Palette& pal = world.data().palette;
    for (const auto& o : world.obstacles()) {
      double ground = world.height_at(o.x, o.y);
      if (o.kind == worldgen::ObstacleKind::tree) {
        add_instance({o.x, o.y, ground + o.height / 2 - 0.25}, {o.radius, o.radius, o.height / 2 + 0.25},
                     shade(pal.trunk, o.shade), o.shade, false);
        // the crown: round for a broadleaf (shape 0.85), tall and narrow for a conifer
        if (o.canopy_radius > 0) {
          const double r = pal.canopy_shape > 1.5 ? o.canopy_radius * 0.6 : o.canopy_radius, h = r * pal.canopy_shape;
          add_instance({o.x, o.y, ground + o.height + h * 0.5 - (pal.canopy_shape > 1.5 ? h * 0.6 : 0)}, {r, r, h},
                       shade(pal.canopy, o.shade), o.shade + 1, true);
        }
      } else {
        add_instance({o.x, o.y, ground + o.height - o.radius}, {o.radius, o.radius, o.radius},
                     shade(pal.rock, o.shade), o.shade + 2, true);
      }
    }
    for (const auto& s : world.scenery()) {
      const std::array<double, 3> col = s.kind == worldgen::SceneryKind::canopy ? pal.scenery_canopy : s.kind == worldgen::SceneryKind::foliage ? pal.foliage : pal.outcrop;
      add_instance({s.x, s.y, world.height_at(s.x, s.y) + s.z}, {s.rx, s.ry, s.rz}, shade(col, s.shade), s.shade + 3, true);
    }
  }

  // llvmpipe pays per instance, so the static objects are baked into one
  // world-space mesh per chunk and detail level instead of being instanced
  void bake_objects() {
    const auto& g = world.grid();
    const double side = config.chunk_cells * g.cell;
    const int gx = static_cast<int>(std::ceil(g.width() / side)) + 1, gy = static_cast<int>(std::ceil(g.depth() / side)) + 1;
    const MeshData unit[3][2] = {{make_sphere(10, 16), make_cylinder(10)},
                                 {make_sphere(5, 8), make_cylinder(8)},
                                 {make_sphere(3, 5), make_cylinder(5)}};
    std::vector<std::vector<const Instance*>> cells(static_cast<std::size_t>(gx) * gy);
    for (const auto& in : instances) {
      int i = std::clamp(static_cast<int>((in.centre.x() - g.x0) / side), 0, gx - 1);
      int j = std::clamp(static_cast<int>((in.centre.y() - g.y0) / side), 0, gy - 1);
      cells[static_cast<std::size_t>(j) * gx + i].push_back(&in);
    }
    std::vector<ObjectVertex> verts;
    std::vector<std::uint32_t> idx;
    for (const auto& cell : cells) {
      if (cell.empty()) continue;
      Chunk grp;
      grp.lo = Eigen::Vector3d::Constant(1e30);
      grp.hi = Eigen::Vector3d::Constant(-1e30);
      for (const Instance* in : cell) {
        Eigen::Vector3d r(in->model[0], in->model[5], in->model[10]);
        grp.lo = grp.lo.cwiseMin(in->centre - r);
        grp.hi = grp.hi.cwiseMax(in->centre + r);
      }
      for (int lod = 0; lod < 3; ++lod) {
        const GLsizei start = static_cast<GLsizei>(idx.size());
        for (const Instance* in : cell) {
          const MeshData& m = unit[lod][in->sphere ? 0 : 1];
          const auto base = static_cast<std::uint32_t>(verts.size());
          const double sx = in->model[0], sy = in->model[5], sz = in->model[10];
          for (const auto& v : m.vertices) {
            ObjectVertex o;
            o.p[0] = static_cast<float>(in->centre.x() + sx * v.p[0]);
            o.p[1] = static_cast<float>(in->centre.y() + sy * v.p[1]);
            o.p[2] = static_cast<float>(in->centre.z() + sz * v.p[2]);
            Eigen::Vector3d n(v.n[0] / sx, v.n[1] / sy, v.n[2] / sz);
            n.normalize();
            for (int c = 0; c < 3; ++c) {
              o.n[c] = static_cast<float>(n[c]);
              o.local[c] = v.p[c];
            }
            std::copy(in->tint, in->tint + 4, o.tint);
            verts.push_back(o);
          }
          for (auto k : m.indices) idx.push_back(base + k);
        }
        grp.offsets.push_back(static_cast<GLsizei>(start * sizeof(std::uint32_t)));
        grp.counts.push_back(static_cast<GLsizei>(idx.size()) - start);
      }
      object_groups.push_back(std::move(grp));
    }
    glGenVertexArrays(1, &objects_vao);
    glBindVertexArray(objects_vao);
    glGenBuffers(1, &objects_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, objects_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(ObjectVertex)), verts.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &objects_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, objects_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(std::uint32_t)), idx.data(), GL_STATIC_DRAW);
    const GLsizei stride = sizeof(ObjectVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ObjectVertex, p)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ObjectVertex, n)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ObjectVertex, tint)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ObjectVertex, local)));
    glBindVertexArray(0);
  }

  // camera-frame culling of a bounding box against the frustum
  struct Frustum {
    Eigen::Isometry3d T_cam_world;
    Eigen::Vector3d eye;
    double tl, tr, tt, tb, n, f;  // tangents of the side planes, clip distances
    bool box_visible(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
      // a plane rejects when all 8 corners are outside it
      int out[6] = {0, 0, 0, 0, 0, 0};
      for (int k = 0; k < 8; ++k) {
        Eigen::Vector3d p(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
        Eigen::Vector3d c = T_cam_world * p;
        out[0] += c.z() < n;
        out[1] += c.z() > f;
        out[2] += c.x() < -tl * c.z();
        out[3] += c.x() > tr * c.z();
        out[4] += c.y() < -tt * c.z();
        out[5] += c.y() > tb * c.z();
      }
      for (int o : out)
        if (o == 8) return false;
      return true;
    }
  };

  void draw(const Eigen::Isometry3d& T_world_robot, std::uint8_t* out) {
    egl.make_current();
    const int W = camera.width(), H = camera.height();
    const Eigen::Isometry3d T_world_cam = T_world_robot * camera.T_robot_camera();
    const Frustum fr = frustum(T_world_cam);
    Eigen::Matrix4f view_proj = (camera.gl_projection() * fr.T_cam_world.matrix()).cast<float>();
    Eigen::Matrix4f inv_view_proj = view_proj.inverse();
    stats = FrameStats{};

    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, W, H);
    glDisable(GL_CULL_FACE);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const Eigen::Vector3f sun = Eigen::Vector3d(config.sun_direction[0], config.sun_direction[1], config.sun_direction[2]).normalized().cast<float>();
    // the sky is the world's (worldgen::Palette)
    auto horizon = to3(world.data().palette.sky_horizon), zenith = to3(world.data().palette.sky_zenith);
    const Eigen::Vector3f eye = fr.eye.cast<float>();
    auto common = [&](GLuint prog) {
      glUseProgram(prog);
      glUniformMatrix4fv(glGetUniformLocation(prog, "view_proj"), 1, GL_FALSE, view_proj.data());
      glUniform3fv(glGetUniformLocation(prog, "sun"), 1, sun.data());
      glUniform1f(glGetUniformLocation(prog, "ambient"), static_cast<float>(config.ambient));
      glUniform1f(glGetUniformLocation(prog, "diffuse"), static_cast<float>(config.diffuse));
      glUniform3fv(glGetUniformLocation(prog, "camera_pos"), 1, eye.data());
      glUniform3fv(glGetUniformLocation(prog, "fog_color"), 1, horizon.data());
      glUniform2f(glGetUniformLocation(prog, "fog_range"), static_cast<float>(config.fog_start), static_cast<float>(config.fog_end));
    };

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    const auto& lod = config.lod_distances;
    // terrain chunks in view, coarser with distance, nearest first
    common(terrain_program);
    terrain_uniforms();
    // terrain detail steps at every LOD distance
    draw_chunks(fr, terrain_vao, chunks, [&](double d) {
      std::size_t level = 0;
      while (level < lod.size() && d > lod[level]) ++level;
      return level;
    }, stats.chunks_drawn);

    // obstacles and scenery: baked groups in view, coarser with distance. From
    // outside every object no back face can show, so they are culled (the
    // back half of each mesh is never shaded); from inside one (the camera in a
    // bush) its inside is what the camera sees, so nothing is culled
    common(static_program);
    glUniform1i(glGetUniformLocation(static_program, "unlit"), 0);
    // objects have three levels: up to the first LOD distance, up to the third, beyond
    const double near_objects = lod.empty() ? 1e9 : lod[0], mid_objects = lod.size() < 3 ? 1e9 : lod[2];
    const bool cull = !eye_inside_an_object(fr.eye);
    if (cull) glEnable(GL_CULL_FACE);
    stats.back_faces_culled = cull;
    draw_chunks(fr, objects_vao, object_groups, [&](double d) -> std::size_t {
      return d < near_objects ? 0 : d < mid_objects ? 1 : 2;
    }, stats.object_groups);
    if (cull) glDisable(GL_CULL_FACE);

    // the sky last, at the far plane, where nothing else was drawn: shaded only there
    glDepthMask(GL_FALSE);
    glUseProgram(sky_program);
    glUniformMatrix4fv(glGetUniformLocation(sky_program, "inv_view_proj"), 1, GL_FALSE, inv_view_proj.data());
    glUniform3fv(glGetUniformLocation(sky_program, "zenith"), 1, zenith.data());
    glUniform3fv(glGetUniformLocation(sky_program, "horizon"), 1, horizon.data());
    glBindVertexArray(sky_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);

    // markers on top of everything, unlit
    if (!markers.empty()) {
      glDisable(GL_DEPTH_TEST);
      common(object_program);
      glUniform1i(glGetUniformLocation(object_program, "unlit"), 1);
      const std::vector<float> mb = marker_instances();
      draw_markers(mb);
      glEnable(GL_DEPTH_TEST);
    }

    read_pixels(out);
  }

  // whether the eye is inside an object's shape, or closer to it than the near
  // plane's corners reach; the meshes lie inside the shapes, so this errs on the inside
  bool eye_inside_an_object(const Eigen::Vector3d& eye) const {
    const double margin = 0.25 + 2 * camera.config().near;
    for (const auto& in : instances) {
      const Eigen::Vector3d d = eye - in.centre;
      const double sx = in.model[0] + margin, sy = in.model[5] + margin, sz = in.model[10] + margin;
      const double radial = (d.x() / sx) * (d.x() / sx) + (d.y() / sy) * (d.y() / sy);
      if (in.sphere ? radial + (d.z() / sz) * (d.z() / sz) < 1 : radial < 1 && std::abs(d.z()) < sz) return true;
    }
    return false;
  }

  // the view volume of the camera at T_world_cam, cut at the fog's end
  Frustum frustum(const Eigen::Isometry3d& T_world_cam) const {
    Frustum fr;
    const int W = camera.width(), H = camera.height();
    fr.T_cam_world = T_world_cam.inverse();
    fr.eye = T_world_cam.translation();
    const Eigen::Matrix3d& K = camera.K();
    fr.tl = K(0, 2) / K(0, 0);
    fr.tr = (W - K(0, 2)) / K(0, 0);
    fr.tt = K(1, 2) / K(1, 1);
    fr.tb = (H - K(1, 2)) / K(1, 1);
    fr.n = camera.config().near;
    fr.f = std::min(camera.config().far, config.fog_end);
    return fr;
  }

  // the terrain program's per-class colours, pattern scales and contrasts, the grid and the textures
  void terrain_uniforms() {
    const auto& g = world.grid();
    const auto& classes = world.classes();
    std::vector<float> cc(48, 0.f), cs(16, 1.f), cn(16, 0.f);
    for (std::size_t k = 0; k < classes.size(); ++k) {
      const auto& a = classes[k].appearance;
      for (int c = 0; c < 3; ++c) cc[k * 3 + c] = static_cast<float>(a.color[c]);
      cs[k] = static_cast<float>(a.scale);
      cn[k] = static_cast<float>(a.contrast);
    }
    glUniform3fv(glGetUniformLocation(terrain_program, "class_color"), 16, cc.data());
    glUniform1fv(glGetUniformLocation(terrain_program, "class_scale"), 16, cs.data());
    glUniform1fv(glGetUniformLocation(terrain_program, "class_contrast"), 16, cn.data());
    glUniform2f(glGetUniformLocation(terrain_program, "grid_origin"), static_cast<float>(g.x0), static_cast<float>(g.y0));
    glUniform1f(glGetUniformLocation(terrain_program, "grid_cell"), static_cast<float>(g.cell));
    glUniform2i(glGetUniformLocation(terrain_program, "grid_size"), g.nx, g.ny);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, class_texture);
    glUniform1i(glGetUniformLocation(terrain_program, "class_map"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, pattern_texture);
    glUniform1i(glGetUniformLocation(terrain_program, "patterns"), 1);
  }

  // the markers as instance rows: a 3x4 scale-and-place matrix and a colour
  std::vector<float> marker_instances() const {
    std::vector<float> mb;
    for (const auto& m : markers) {
      float row[16] = {0};
      for (int r = 0; r < 3; ++r) {
        row[r * 4 + r] = static_cast<float>(m.radius);
        row[r * 4 + 3] = static_cast<float>(m.position[r]);
      }
      for (int c = 0; c < 3; ++c) row[12 + c] = static_cast<float>(m.color[c]);
      mb.insert(mb.end(), row, row + 16);
    }
    return mb;
  }

  // the frame into out, top row first (GL rows run bottom to top)
  void read_pixels(std::uint8_t* out) const {
    const int W = camera.width(), H = camera.height();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, out);
    std::vector<std::uint8_t> row(static_cast<std::size_t>(W) * 3);
    for (int r = 0; r < H / 2; ++r) {
      std::uint8_t* a = out + static_cast<std::size_t>(r) * W * 3;
      std::uint8_t* b = out + static_cast<std::size_t>(H - 1 - r) * W * 3;
      std::memcpy(row.data(), a, row.size());
      std::memcpy(a, b, row.size());
      std::memcpy(b, row.data(), row.size());
    }
  }

  // draws, in one call, every chunk in view within the fog at the level of
  // detail its distance asks for; counts what was drawn
  template <class LevelOf>
  void draw_chunks(const Frustum& fr, GLuint vao, const std::vector<Chunk>& list, const LevelOf& level_of, int& drawn) {
    draw_offsets.clear();
    draw_counts.clear();
    visible.clear();
    for (const auto& ch : list) {
      if (!fr.box_visible(ch.lo, ch.hi)) continue;
      Eigen::Vector3d nearest = fr.eye.cwiseMax(ch.lo).cwiseMin(ch.hi);
      double d = (nearest - fr.eye).norm();
      if (d > config.fog_end) continue;
      visible.push_back({d, &ch});
    }
    // nearest first: what is hidden fails the depth test before it is shaded
    std::stable_sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, ch] : visible) {
      std::size_t level = level_of(d);
      draw_offsets.push_back(reinterpret_cast<const GLvoid*>(static_cast<std::uintptr_t>(ch->offsets[level])));
      draw_counts.push_back(ch->counts[level]);
      stats.triangles += ch->counts[level] / 3;
      ++drawn;
    }
    glBindVertexArray(vao);
    if (!draw_counts.empty())
      glMultiDrawElements(GL_TRIANGLES, draw_counts.data(), GL_UNSIGNED_INT, draw_offsets.data(),
                          static_cast<GLsizei>(draw_counts.size()));
  }

  void draw_markers(const std::vector<float>& data) {
    if (data.empty()) return;
    GpuMesh& m = marker_mesh;
    GLsizei n = static_cast<GLsizei>(data.size() / 16);
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glDrawElementsInstanced(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr, n);
    stats.triangles += m.triangles * n;
  }
};

Renderer::Renderer(const worldgen::World& world, const CameraConfig& camera, const RenderConfig& config)
    : impl_(std::make_unique<Impl>(world, camera, config)) {}

Renderer::~Renderer() = default;

const Camera& Renderer::camera() const { return impl_->camera; }

Image Renderer::render(const Eigen::Isometry3d& T_world_robot) {
  Image img;
  img.width = impl_->camera.width();
  img.height = impl_->camera.height();
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  impl_->draw(T_world_robot, img.rgb.data());
  return img;
}

void Renderer::render_into(const Eigen::Isometry3d& T_world_robot, std::uint8_t* rgb) { impl_->draw(T_world_robot, rgb); }

void Renderer::set_markers(std::vector<Marker> markers) { impl_->markers = std::move(markers); }

const FrameStats& Renderer::last_frame() const { return impl_->stats; }

}  // namespace tcva::render
