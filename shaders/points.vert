#version 330 core
// One dot per instance (a vertex index), a screen-space square around it.
layout(location = 0) in uint aVertex;

uniform samplerBuffer uPositions;
uniform vec2 uOffset;
uniform float uPixelsPerUnit;
uniform vec2 uHalfViewport;
uniform float uRadius; // pixels

out vec2 vLocal; // pixels from the dot's centre

void main() {
  vec2 centre = (texelFetch(uPositions, int(aVertex)).xy + uOffset) * uPixelsPerUnit;
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vLocal = corner * (uRadius + 1.0);
  gl_Position = vec4((centre + vLocal) / uHalfViewport, 0.0, 1.0);
}
