#version 330 core
// Screen-space UI in pixels, y downwards from the top-left corner.
layout(location = 0) in vec2 aPixel;
layout(location = 1) in float aT;   // colour-map coordinate, < 0: use aColor
layout(location = 2) in vec4 aColor;

uniform vec2 uViewport;

out float vT;
out vec4 vColor;

void main() {
  vT = aT;
  vColor = aColor;
  gl_Position = vec4(aPixel.x / uViewport.x * 2.0 - 1.0, 1.0 - aPixel.y / uViewport.y * 2.0, 0.0, 1.0);
}
