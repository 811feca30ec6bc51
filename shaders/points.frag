#version 330 core
// A filled disc with a rim, anti-aliased by distance.
uniform float uRadius;
uniform float uRim; // rim width, pixels
uniform vec4 uColor;
uniform vec4 uRimColor;

in vec2 vLocal;
out vec4 fragColor;

void main() {
  float d = length(vLocal);
  float outer = clamp(uRadius + 0.5 - d, 0.0, 1.0);
  if (outer <= 0.0)
    discard;
  float inner = clamp(uRadius - uRim + 0.5 - d, 0.0, 1.0);
  vec4 c = mix(uRimColor, uColor, inner);
  fragColor = vec4(c.rgb, c.a * outer);
}
