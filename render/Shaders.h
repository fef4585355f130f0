#pragma once

namespace pivot::render::shaders {

// Triangles and lines in the world. With `lit` set, a vertex with a normal is shaded by a key
// and a fill light from above; floor markings (normal zero) and the top view stay flat, so
// their colours are exactly the palette's.
inline constexpr const char* kMeshVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 worldToClip;
uniform int lit;
out vec4 vColor;
void main() {
  gl_Position = worldToClip * vec4(position, 1.0);
  float shade = 1.0;
  if (lit == 1 && dot(normal, normal) > 0.25) {
    vec3 n = normalize(normal);
    shade = 0.45 + 0.45 * max(dot(n, normalize(vec3(0.35, -0.45, 0.82))), 0.0)
                 + 0.20 * max(dot(n, normalize(vec3(-0.6, 0.5, 0.3))), 0.0);
  }
  vColor = vec4(min(color.rgb * shade, vec3(1.0)), color.a);
}
)glsl";

inline constexpr const char* kMeshFragment = R"glsl(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)glsl";

// Point sprites a fixed number of pixels across; the shape is cut out of the sprite's square
// and given a thin dark rim so markers stand out on any background.
inline constexpr const char* kMarkerVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 2) in float size;
layout(location = 3) in float shape;
uniform mat4 worldToClip;
out vec4 vColor;
flat out int vShape;
out float vSize;
void main() {
  gl_Position = worldToClip * vec4(position, 1.0);
  gl_PointSize = size;
  vColor = color;
  vShape = int(shape + 0.5);
  vSize = size;
}
)glsl";

inline constexpr const char* kMarkerFragment = R"glsl(#version 330 core
in vec4 vColor;
flat in int vShape;
in float vSize;
out vec4 fragColor;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;  // [-1, 1], y down
  float d;                              // <= 1 inside the shape
  if (vShape == 0 || vShape == 4) d = length(p);
  else if (vShape == 1) d = max(abs(p.x), abs(p.y));
  else if (vShape == 2) d = abs(p.x) + abs(p.y);
  else d = max(abs(p.x) * 1.73 + p.y, -p.y * 2.0) * 0.75 + 0.25;  // triangle, apex up
  if (d > 1.0) discard;
  float rim = 1.0 - 2.4 / max(vSize, 1.0);
  if (vShape == 4 && d < rim - 0.25) discard;  // a ring is a rim with a hollow
  fragColor = d > rim ? vec4(vColor.rgb * 0.35, vColor.a) : vColor;
}
)glsl";

// Screen-space text and swatches in pixels (row 0 at the top), alpha from the font atlas.
inline constexpr const char* kTextVertex = R"glsl(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform vec2 viewport;
out vec2 vUv;
out vec4 vColor;
void main() {
  gl_Position = vec4(position.x / viewport.x * 2.0 - 1.0, 1.0 - position.y / viewport.y * 2.0,
                     0.0, 1.0);
  vUv = uv;
  vColor = color;
}
)glsl";

inline constexpr const char* kTextFragment = R"glsl(#version 330 core
in vec2 vUv;
in vec4 vColor;
uniform sampler2D atlas;
out vec4 fragColor;
void main() { fragColor = vec4(vColor.rgb, vColor.a * texture(atlas, vUv).r); }
)glsl";

}  // namespace pivot::render::shaders
