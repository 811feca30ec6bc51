#version 330 core
// One edge per instance, drawn as a screen-space quad (4-vertex strip) of
// uHalfWidth pixels on each side plus a pixel of anti-aliasing fringe.
layout(location = 0) in uvec2 aEnds; // vertex indices

uniform samplerBuffer uPositions; // float2 per vertex, relative to the origin
uniform vec2 uOffset;
uniform float uPixelsPerUnit;
uniform vec2 uHalfViewport;
uniform float uHalfWidth;  // pixels
uniform float uFadeLength; // edges shorter than this on screen fade; 0: never

out float vAcross; // signed distance from the centre line, pixels
out float vFade;

void main() {
  vec2 p0 = (texelFetch(uPositions, int(aEnds.x)).xy + uOffset) * uPixelsPerUnit;
  vec2 p1 = (texelFetch(uPositions, int(aEnds.y)).xy + uOffset) * uPixelsPerUnit;
  vec2 d = p1 - p0;
  float len = length(d);
  vec2 along = len > 0.0 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-along.y, along.x);
  float end = float(gl_VertexID & 1);             // 0 at p0, 1 at p1
  float side = float(gl_VertexID >> 1) * 2.0 - 1.0; // -1 or +1
  float reach = uHalfWidth + 1.0;
  // Square caps of half the width, so edges meet without notches at vertices.
  vec2 pixels = mix(p0, p1, end) + along * (end * 2.0 - 1.0) * uHalfWidth + normal * side * reach;
  vAcross = side * reach;
  vFade = uFadeLength > 0.0 ? smoothstep(0.25 * uFadeLength, uFadeLength, len) : 1.0;
  gl_Position = vec4(pixels / uHalfViewport, 0.0, 1.0);
}
