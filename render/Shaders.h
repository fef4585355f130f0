#pragma once

namespace pivot::render::shaders {

// Flat-coloured 2D triangles: floor coordinates go to clip space by a scale and an offset.
inline constexpr const char* kFlatVertex = R"glsl(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
uniform vec4 worldToClip;  // xy: scale, zw: offset
out vec4 vColor;
void main() {
  gl_Position = vec4(position * worldToClip.xy + worldToClip.zw, 0.0, 1.0);
  vColor = color;
}
)glsl";

inline constexpr const char* kFlatFragment = R"glsl(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; }
)glsl";

}  // namespace pivot::render::shaders
