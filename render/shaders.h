// GLSL sources of the renderer: one lit program for meshes, one for the sea, one for the
// sky. Lighting: a directional sun (Lambert + a little specular), a sky/ground hemisphere
// ambient, and distance haze fading into the horizon colour (u_fog_density 0 = off).
// llvmpipe shades on the CPU, so the per-pixel work is kept small: the sea is lit per
// vertex (its grid is dense where the camera is close) and the sky interpolates its view
// ray across a screen-covering triangle (a ray is linear in screen position).
#pragma once

namespace heavesim::render {

// the sky's colours, shared by the three programs so the far sea meets the horizon
#define HEAVESIM_SKY_GLSL                                                              \
  "const vec3 kZenith = vec3(0.26, 0.47, 0.78);\n"                                   \
  "const vec3 kHorizon = vec3(0.74, 0.83, 0.92);\n"                                  \
  "const vec3 kFarSea = vec3(0.36, 0.50, 0.60);\n"                                   \
  "vec3 Sky(vec3 d) {\n"                                                             \
  "  if (d.z < 0.0) return mix(kHorizon, kFarSea, clamp(-d.z * 6.0, 0.0, 1.0));\n"   \
  "  return mix(kHorizon, kZenith, sqrt(clamp(d.z, 0.0, 1.0)));\n"                   \
  "}\n"                                                                              \
  "vec3 Haze(vec3 c, float distance_m, float density) {\n"                           \
  "  float d = distance_m * density;\n"                                              \
  "  return mix(c, kHorizon, 1.0 - exp(-d * d));\n"                                  \
  "}\n"

inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_colour = a_colour;
  gl_Position = u_view_proj * w;
}
)";

// The mesh fragment shader after its "#version" and these defines: HULL 1 for the hull
// (the waterline from the sea patch, the sides' shading), SHADOWS 1 for the casters'
// shadows (the hull above water: the deck takes the crane's and the load's). Three
// programs (other parts; the hull; the hull under water) rather than branches on
// uniforms: llvmpipe runs both sides of a branch.
inline constexpr const char* kMeshFragmentBody = HEAVESIM_SKY_GLSL R"(
in vec3 v_world;
in vec3 v_normal;
in vec3 v_colour;
uniform vec3 u_sun;          // unit vector towards the sun
uniform vec3 u_eye;
uniform float u_fog_density; // 1 / haze distance, 1/m
uniform float u_waterline_z; // the sea over the load; fragments below it are under water
uniform sampler2D u_sea_patch; // HULL: the sea under the hull
uniform vec4 u_sea_rect;     // x0, y0, 1 / side, 1 / side of u_sea_patch
uniform int u_underwater_pass; // 1: only the submerged fragments, seen through the sea
// the shadow casters: capsules from a along d, radius in a.w; per caster the sun's part
// of d (d.w = s.d) and 1 / (d.d - (s.d)^2) (0 when d runs along the sun), set per frame
const int kMaxCasters = 3;
uniform vec4 u_caster_a[kMaxCasters];
uniform vec4 u_caster_d[kMaxCasters];
uniform float u_caster_inv[kMaxCasters];
out vec4 frag;
const vec3 kUnderwater = vec3(0.05, 0.32, 0.36);
const vec3 kFoam = vec3(0.86, 0.91, 0.93);
// the sun's light at p past the casters (1: lit, 0: in shadow): the distance from the ray
// p + t s (t >= 0, s towards the sun) to each capsule's segment a + u d (u in [0, 1]) at
// the lines' closest points, clamped; a soft edge of the sun's half-degree penumbra plus 5 cm
float Sunlit(vec3 p) {
  float lit = 1.0;
  for (int k = 0; k < kMaxCasters; ++k) {  // a constant count: unrolled
    vec3 w = p - u_caster_a[k].xyz, d = u_caster_d[k].xyz;
    float sw = dot(u_sun, w), b = u_caster_d[k].w;
    float u = clamp((dot(d, w) - b * sw) * u_caster_inv[k], 0.0, 1.0);
    float t = max(u * b - sw, 0.0);
    float miss_m = length(w + t * u_sun - u * d) - u_caster_a[k].w;
    float edge_m = 0.05 + 0.0047 * t;
    lit *= smoothstep(-edge_m, edge_m, miss_m);  // an unused slot has radius -1e6
  }
  return lit;
}
void main() {
#if HULL
  float sea_z = texture(u_sea_patch, (v_world.xy - u_sea_rect.xy) * u_sea_rect.zw).r;
#else
  float sea_z = u_waterline_z;
#endif
  float depth_m = sea_z - v_world.z;  // below the local surface: > 0
  bool under = depth_m > 0.0;
  if (u_underwater_pass == 1 && !under) discard;
  vec3 n = normalize(v_normal);
  vec3 to_eye = u_eye - v_world;
  float distance_m = length(to_eye);
  to_eye /= distance_m;
  if (dot(n, to_eye) < 0.0) n = -n;  // two-sided: the inside of open meshes
#if SHADOWS
  float sunlit = Sunlit(v_world);
#else
  float sunlit = 1.0;
#endif
  float diffuse = max(dot(n, u_sun), 0.0) * sunlit;
  vec3 c = v_colour * (0.40 + 0.18 * n.z + 0.72 * diffuse);
  // a soft highlight: (r.s)^16 by squaring
  float s = max(dot(reflect(-to_eye, n), u_sun), 0.0);
  s *= s; s *= s; s *= s; s *= s;
  c += vec3(0.12) * s * sunlit;
  float alpha = 0.6;
#if HULL
  {
    // the hull's sides: darker towards the water (less sky seen past the waves, wet
    // plating), a wet band just above the surface and a line of foam where it cuts them
    float above_m = -depth_m;
    c *= 0.80 + 0.20 * smoothstep(0.0, 4.0, above_m);
    c *= mix(0.72, 1.0, smoothstep(0.0, 0.5, above_m));
    float line_m = max(0.05, 1.5 * fwidth(depth_m));
    c = mix(c, kFoam, 0.85 * (1.0 - smoothstep(0.0, line_m, abs(depth_m))));
    // under water the hull fades into the sea's colour with depth (e-folding 2 m)
    float murk = under ? 1.0 - exp(-depth_m / 2.0) : 0.0;
    if (under) c = mix(mix(c, kUnderwater, 0.35), kUnderwater, murk);
    alpha = 0.9 * (1.0 - murk);
  }
#else
  // the submerged part of the load: tinted the sea's colour, and seen through the
  // surface (the underwater pass blends it over the opaque sea)
  if (under) c = mix(c, kUnderwater, 0.55);
#endif
  frag = vec4(Haze(c, distance_m, u_fog_density), u_underwater_pass == 1 ? alpha : 1.0);
}
)";

// the sea, lit per vertex: diffuse body colour, fresnel reflection of the sky, sun glint
inline constexpr const char* kSeaVertex = "#version 330 core\n" HEAVESIM_SKY_GLSL R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view_proj;
uniform vec3 u_sun;
uniform vec3 u_eye;
uniform float u_fog_density;
out vec3 v_colour;
void main() {
  // slopes of a real sea are a few percent: the shading (not the geometry) triples them
  // so that waves read on screen; crests are a little lighter than troughs
  vec3 n = normalize(vec3(3.0 * a_normal.xy, a_normal.z));
  vec3 to_eye = u_eye - a_position;
  float distance_m = length(to_eye);
  to_eye /= distance_m;
  float diffuse = max(dot(n, u_sun), 0.0);
  vec3 body = a_colour * (0.25 + 0.75 * diffuse) * (1.0 + 0.15 * clamp(a_position.z, -1.5, 1.5));
  vec3 r = reflect(-to_eye, n);
  float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, to_eye), 0.0), 5.0);
  vec3 c = mix(body, Sky(vec3(r.xy, abs(r.z))), clamp(fresnel, 0.0, 0.9));
  c += vec3(1.0, 0.95, 0.85) * 0.7 * pow(max(dot(r, u_sun), 0.0), 120.0);
  v_colour = Haze(c, distance_m, u_fog_density);
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kColourFragment = R"(#version 330 core
in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); }
)";

// a triangle covering the screen, carrying the (unnormalised) view ray of each corner
inline constexpr const char* kSkyVertex = R"(#version 330 core
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec2 u_tan_half;  // tan(fov / 2) * aspect, tan(fov / 2)
out vec3 v_ray;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_ray = u_forward + p.x * u_tan_half.x * u_right + p.y * u_tan_half.y * u_up;
  gl_Position = vec4(p, 1.0, 1.0);  // on the far plane: depth 1, where nothing was drawn
}
)";

inline constexpr const char* kSkyFragment = "#version 330 core\n" HEAVESIM_SKY_GLSL R"(
in vec3 v_ray;
out vec4 frag;
void main() { frag = vec4(Sky(normalize(v_ray)), 1.0); }
)";

#undef HEAVESIM_SKY_GLSL

}  // namespace heavesim::render
