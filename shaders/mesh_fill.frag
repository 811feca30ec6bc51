#version 330 core
// One flat colour per triangle: its value is texel gl_PrimitiveID of a
// buffer texture (triangle i of the indexed draw is primitive i), mapped
// through the colour-map texture.
uniform samplerBuffer uValues;
uniform sampler1D uColorMap;
uniform float uMapSize;
uniform vec2 uRange; // value at t = 0 and t = 1
uniform vec4 uNanColor;

out vec4 fragColor;

void main() {
  float v = texelFetch(uValues, gl_PrimitiveID).r;
  if (isnan(v) || isinf(v)) {
    fragColor = uNanColor;
    return;
  }
  float t = clamp((v - uRange.x) / (uRange.y - uRange.x), 0.0, 1.0);
  // Texel centres: t = 0 at the first, t = 1 at the last.
  fragColor = vec4(texture(uColorMap, (t * (uMapSize - 1.0) + 0.5) / uMapSize).rgb, 1.0);
}
