#version 330 core
// Triangles of the 2D mesh. Positions are relative to an origin near the
// mesh; uOffset = origin - view centre (mesh units).
layout(location = 0) in vec2 aPosition;

uniform vec2 uOffset;
uniform float uPixelsPerUnit;
uniform vec2 uHalfViewport; // pixels

void main() {
  vec2 pixels = (aPosition + uOffset) * uPixelsPerUnit; // from the picture centre, y up
  gl_Position = vec4(pixels / uHalfViewport, 0.0, 1.0);
}
