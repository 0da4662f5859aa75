// GLSL sources (internal). Lighting is per vertex and the fragment work minimal: llvmpipe
// shades pixels on the CPU, so every fragment instruction costs at full resolution.
#pragma once

namespace rcvsim::render::shaders {

// Per-vertex sun, sky and fog shared by the lit and the plant vertex shaders (prepended to
// both after the version line).
inline constexpr const char* kLighting = R"(
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
uniform vec3 u_sky_color;
uniform vec3 u_fog_color;
uniform float u_fog_density;
vec3 lit(vec3 base, vec3 n) {
  float sun = max(dot(n, u_sun_dir), 0.0);
  float sky = 0.7 + 0.3 * n.z;  // hemisphere ambient: the sky is brighter than the ground
  return base * (u_sun_color * sun + u_sky_color * sky);
}
float fogAt(vec3 p) {
  float d = distance(p, u_eye) * u_fog_density;
  return 1.0 - exp(-d * d);
}
)";

inline constexpr const char* kLitVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_belt;
out vec3 v_color;
out float v_fog;
out float v_belt;
out float v_is_belt;
void main() {
  gl_Position = u_view_proj * vec4(a_position, 1.0);
  v_color = lit(a_color.rgb, normalize(a_normal));
  v_fog = fogAt(a_position);
  v_belt = a_belt;
  v_is_belt = 1.0 - a_color.a;
}
)";

// The ground: lit and fogged per vertex, so that its fragments, most of every view, only copy
// one colour (the belts' stripes are for the moving things alone).
inline constexpr const char* kGroundVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
out vec3 v_color;
void main() {
  gl_Position = u_view_proj * vec4(a_position, 1.0);
  v_color = mix(lit(a_color.rgb, normalize(a_normal)), u_fog_color, fogAt(a_position));
}
)";

// Plants: one shared mesh per kind, instanced. The wind bends each plant by the square of the
// height up its model, with gusts that run across the ground, so the foot stays put.
inline constexpr const char* kPlantVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 4) in vec4 i_place;  // foot (world), yaw
layout(location = 5) in vec3 i_shape;  // scale, colour shade, rank (uniform in 0..1)
uniform float u_time;
uniform vec2 u_wind;     // m/s, the way it blows
uniform float u_sway;    // sideways give at the top per m/s of wind (m)
uniform float u_height;  // model height (m)
uniform float u_fade;    // distance where the kind is scaled away (m); 0: never
uniform float u_thin;    // distance past which the kind thins out (m); 0: never
uniform float u_thin_growth;  // how much larger the thinned survivors may grow, at most
out vec3 v_color;
void main() {
  float c = cos(i_place.w), s = sin(i_place.w);
  vec3 local = a_position * i_shape.x;
  vec3 p = vec3(c * local.x - s * local.y, s * local.x + c * local.y, local.z);
  float bend = a_position.z / u_height;
  float gust = 0.65 + 0.35 * sin(u_time * 1.7 + dot(i_place.xy, vec2(0.31, 0.23)));
  p.xy += u_wind * (u_sway * bend * bend * gust);
  float dist = distance(i_place.xyz, u_eye);
  float size = 1.0;
  // small plants shrink into the ground towards their draw distance instead of popping
  if (u_fade > 0.0) size = clamp((u_fade - dist) / (0.25 * u_fade), 0.0, 1.0);
  // past u_thin only (u_thin / d)^2 of them stay, a little larger, so the screen holds about
  // as many as up close; the rest collapse to a point and cost no rasterising
  if (u_thin > 0.0 && dist > u_thin) {
    float keep = (u_thin / dist) * (u_thin / dist);
    size *= i_shape.z < keep ? min(u_thin_growth, inversesqrt(keep)) : 0.0;
  }
  vec3 world = i_place.xyz + p * size;
  gl_Position = u_view_proj * vec4(world, 1.0);
  vec3 n = vec3(c * a_normal.x - s * a_normal.y, s * a_normal.x + c * a_normal.y, a_normal.z);
  v_color = mix(lit(a_color.rgb * i_shape.y, normalize(n)), u_fog_color, fogAt(world));
}
)";

inline constexpr const char* kLitFragment = R"(#version 450 core
in vec3 v_color;
in float v_fog;
in float v_belt;
in float v_is_belt;
uniform vec3 u_fog_color;
out vec4 o_color;
void main() {
  // track links every 0.15 m: dark grooves that move with the belt
  float link = step(0.3, fract(v_belt * 6.6667));
  vec3 c = v_color * mix(1.0, 0.45 + 0.55 * link, v_is_belt);
  o_color = vec4(mix(c, u_fog_color, v_fog), 1.0);
}
)";

// The sky: a dome of directions around the eye, coloured per vertex (fog at the horizon and
// below, a deeper blue towards the zenith). Shaded per pixel over a full-screen triangle it cost
// 4.8 ms of a 1920x1080 frame on llvmpipe; its rings are close near the horizon, where the
// gradient (the square root of the height) changes fastest.
inline constexpr const char* kSkyVertex = R"(#version 450 core
layout(location = 0) in vec3 a_direction;  // unit, world frame
uniform mat4 u_view_proj;
uniform vec3 u_sun_color;
uniform vec3 u_sky_color;
uniform vec3 u_fog_color;
out vec3 v_color;
void main() {
  vec3 zenith = u_sky_color * vec3(0.45, 0.75, 1.18);  // deep blue under a noon sky
  v_color = mix(u_fog_color, zenith, sqrt(clamp(a_direction.z, 0.0, 1.0)));
  // a direction (w = 0) has no position: the dome stays around the eye, just inside the far
  // plane, behind everything drawn
  gl_Position = u_view_proj * vec4(a_direction, 0.0);
  gl_Position.z = 0.999999 * gl_Position.w;
}
)";

// the sky's, the ground's and the plants' fragments: the colour their vertices gave
inline constexpr const char* kColourFragment = R"(#version 450 core
in vec3 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color, 1.0); }
)";

// The sun's glow, added over the sky: a square of directions around the sun out to where the
// glow, pow(cos, 600), falls under a grey level (8 degrees), so only its pixels are shaded.
inline constexpr const char* kSunVertex = R"(#version 450 core
uniform mat4 u_view_proj;
uniform vec3 u_sun_dir;
out vec3 v_direction;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;  // strip
  vec3 side = abs(u_sun_dir.z) < 0.99 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 right = normalize(cross(u_sun_dir, side));
  vec3 up = cross(right, u_sun_dir);
  v_direction = u_sun_dir + 0.1405 * (corner.x * right + corner.y * up);  // tan 8 degrees
  gl_Position = u_view_proj * vec4(v_direction, 0.0);
  gl_Position.z = 0.999999 * gl_Position.w;
}
)";

inline constexpr const char* kSunFragment = R"(#version 450 core
in vec3 v_direction;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
out vec4 o_color;
void main() {
  float glow = 1.3 * pow(max(dot(normalize(v_direction), u_sun_dir), 0.0), 600.0);
  o_color = vec4(u_sun_color * glow, 1.0);  // added to the sky
}
)";

// HUD: quads in screen pixels (top-left origin); images are copied texel for texel. Quads lie
// at depth 0, so that a view drawn after a picture was copied into its slot draws around it.
inline constexpr const char* kQuadVertex = R"(#version 450 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color;
uniform vec2 u_screen;
out vec4 v_color;
void main() {
  gl_Position = vec4(a_position.x / u_screen.x * 2.0 - 1.0, 1.0 - a_position.y / u_screen.y * 2.0,
                     -1.0, 1.0);
  v_color = a_color;
}
)";

inline constexpr const char* kQuadFragment = R"(#version 450 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

inline constexpr const char* kImageFragment = R"(#version 450 core
uniform sampler2D u_image;
uniform ivec2 u_offset;  // atlas texel minus screen pixel, so the copy is exact
out vec4 o_color;
void main() { o_color = texelFetch(u_image, ivec2(gl_FragCoord.xy) + u_offset, 0); }
)";

// A camera feed's picture stretched over the viewport: one triangle covering it, the picture's
// top row at the viewport's top (pictures are stored top row first).
inline constexpr const char* kFeedVertex = R"(#version 450 core
out vec2 v_uv;
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kFeedFragment = R"(#version 450 core
uniform sampler2D u_image;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = vec4(texture(u_image, v_uv).rgb, 1.0); }
)";

// Dust: one camera-facing octagon per sprite instance (a triangle strip of 8 corners from
// gl_VertexID), which covers its disc with 17 % fewer fragments than a square. The disc's
// opacity falls off as 1 - r^2. A thinned cloud's sprites (see dust_renderer.h) come with the
// opacity of the several each stands for, set on the CPU: a pow per fragment cost more than the
// blend on llvmpipe.
inline constexpr const char* kDustVertex = R"(#version 450 core
layout(location = 0) in vec4 a_sphere;  // centre (world), radius
layout(location = 1) in vec4 a_color;   // linear rgb, opacity at the centre
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_near;
uniform vec3 u_light;
uniform vec3 u_fog_color;
uniform float u_fog_density;
out vec2 v_uv;
out vec4 v_color;
void main() {
  // strip order 0 1 7 2 6 3 5 4 around the octagon; corners at 22.5 + 45 k degrees
  const int strip[8] = int[8](0, 1, 7, 2, 6, 3, 5, 4);
  float angle = (float(strip[gl_VertexID]) + 0.5) * 0.785398;
  vec2 corner = vec2(cos(angle), sin(angle)) * 1.082392;  // 1 / cos(22.5): circumscribes
  vec3 to_centre = a_sphere.xyz - u_eye;
  float dist = max(length(to_centre), 1e-4);
  vec3 d = to_centre / dist;
  vec3 right = cross(d, vec3(0.0, 0.0, 1.0));
  right = dot(right, right) < 1e-6 ? vec3(1.0, 0.0, 0.0) : normalize(right);
  vec3 up = cross(right, d);
  // a sprite around the camera still veils it: keep its quad just beyond the near plane
  float at = max(dist, u_near * 1.5);
  vec3 p = u_eye + d * at + (right * corner.x + up * corner.y) * a_sphere.w * (at / dist);
  gl_Position = u_view_proj * vec4(p, 1.0);
  float f = dist * u_fog_density;
  vec3 c = mix(a_color.rgb * u_light, u_fog_color, 1.0 - exp(-f * f));
  v_color = vec4(c, a_color.a);
  v_uv = corner;
}
)";

inline constexpr const char* kDustFragment = R"(#version 450 core
in vec2 v_uv;
in vec4 v_color;
out vec4 o_color;
void main() {
  float falloff = 1.0 - dot(v_uv, v_uv);
  if (falloff <= 0.0) discard;
  float a = v_color.a * falloff;
  o_color = vec4(v_color.rgb * a, a);  // premultiplied
}
)";

}  // namespace rcvsim::render::shaders
