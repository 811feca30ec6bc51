#version 330 core
uniform vec4 uColor;
uniform float uHalfWidth;

in float vAcross;
in float vFade;
out vec4 fragColor;

void main() {
  // Part of a one-pixel box across the line that the line covers (exact for
  // axis-aligned lines, close otherwise); thin lines get fainter, not thinner.
  float coverage = clamp(min(uHalfWidth, vAcross + 0.5) - max(-uHalfWidth, vAcross - 0.5), 0.0, 1.0);
  if (coverage * vFade <= 0.0)
    discard;
  fragColor = vec4(uColor.rgb, uColor.a * coverage * vFade);
}
