#pragma once
// GLSL 3.30 core sources of the three programs: sky, terrain, objects

namespace tcva::render::shaders {

inline constexpr const char* kSkyVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  ndc = p;
  gl_Position = vec4(p, 0.999999, 1.0);
}
)";

inline constexpr const char* kSkyFragment = R"(#version 330 core
in vec2 ndc;
uniform mat4 inv_view_proj;
uniform vec3 zenith;
uniform vec3 horizon;
out vec4 color;
void main() {
  vec4 a = inv_view_proj * vec4(ndc, -1.0, 1.0);
  vec4 b = inv_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  float t = clamp(dir.z * 2.5, 0.0, 1.0);
  color = vec4(pow(mix(horizon, zenith, sqrt(t)), vec3(1.0 / 2.2)), 1.0);
}
)";

// lighting shared by every lit surface: sun and ambient light, distance fog of
// one constant colour, gamma. Ground and objects must shade alike, so nothing on
// the ground can depend on the scenery (see docs/design.md).
inline constexpr const char* kShading = R"(
uniform vec3 sun;
uniform float ambient;
uniform float diffuse;
uniform vec3 camera_pos;
uniform vec3 fog_color;
uniform vec2 fog_range;
vec4 shade(vec3 albedo, vec3 normal, vec3 world_pos) {
  vec3 lit = albedo * (ambient + diffuse * max(dot(normalize(normal), sun), 0.0));
  float dist = length(world_pos - camera_pos);
  float fog = clamp((dist - fog_range.x) / max(fog_range.y - fog_range.x, 1e-3), 0.0, 1.0);
  return vec4(pow(mix(lit, fog_color, fog), vec3(1.0 / 2.2)), 1.0);
}
)";

inline constexpr const char* kTerrainVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_proj;
out vec3 world_pos;
out vec3 world_normal;
void main() {
  world_pos = position;
  world_normal = normal;
  gl_Position = view_proj * vec4(position, 1.0);
}
)";

// ground: each class's baked, mipmapped pattern modulates brightness around its base colour
inline constexpr const char* kTerrainFragment = R"(#version 330 core
in vec3 world_pos;
in vec3 world_normal;
uniform usampler2D class_map;
uniform vec2 grid_origin;
uniform float grid_cell;
uniform ivec2 grid_size;
uniform vec3 class_color[16];
uniform sampler2DArray patterns;
uniform float class_scale[16];
uniform float class_contrast[16];
out vec4 color;
SHADING

void main() {
  ivec2 ij = clamp(ivec2(floor((world_pos.xy - grid_origin) / grid_cell + 0.5)), ivec2(0), grid_size - 1);
  int k = int(texelFetch(class_map, ij, 0).r);
  // one texture tile holds kFeaturesPerTile features of class_scale metres
  float m = texture(patterns, vec3(world_pos.xy / (class_scale[k] * FEATURES_PER_TILE), float(k))).r * 2.0 - 1.0;
  vec3 albedo = class_color[k] * max(0.0, 1.0 + class_contrast[k] * m);
  color = shade(albedo, world_normal, world_pos);
}
)";

// instanced unit meshes (markers)
inline constexpr const char* kObjectVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 model0;
layout(location = 3) in vec4 model1;
layout(location = 4) in vec4 model2;
layout(location = 5) in vec4 tint;   // rgb, seed
uniform mat4 view_proj;
out vec3 world_pos;
out vec3 world_normal;
out vec3 local_pos;
out vec4 object_tint;
void main() {
  mat4 model = transpose(mat4(model0, model1, model2, vec4(0, 0, 0, 1)));
  vec4 wp = model * vec4(position, 1.0);
  world_pos = wp.xyz;
  // models are axis-aligned scale + translation, so normals scale inversely
  world_normal = normalize(normal / vec3(model0.x, model1.y, model2.z));
  local_pos = position;
  object_tint = tint;
  gl_Position = view_proj * wp;
}
)";

// static obstacles and scenery, baked into world-space meshes per chunk
inline constexpr const char* kStaticVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tint;   // rgb, seed
layout(location = 3) in vec3 local;  // position on the unit mesh, for surface detail
uniform mat4 view_proj;
out vec3 world_pos;
out vec3 world_normal;
out vec3 local_pos;
out vec4 object_tint;
void main() {
  world_pos = position;
  world_normal = normal;
  local_pos = local;
  object_tint = tint;
  gl_Position = view_proj * vec4(position, 1.0);
}
)";

inline constexpr const char* kObjectFragment = R"(#version 330 core
in vec3 world_pos;
in vec3 world_normal;
in vec3 local_pos;
in vec4 object_tint;
uniform int unlit;
out vec4 color;
SHADING
float h3(vec3 p) { return fract(sin(dot(p, vec3(12.9898, 78.233, 37.719))) * 43758.5453); }
void main() {
  if (unlit == 1) { color = vec4(object_tint.rgb, 1.0); return; }
  // coarse blotches in object space so surfaces are not flat colour
  vec3 q = floor(local_pos * 4.0 + object_tint.w * 13.0);
  vec3 albedo = object_tint.rgb * (0.85 + 0.3 * h3(q));
  color = shade(albedo, world_normal, world_pos);
}
)";

}  // namespace tcva::render::shaders
