#version 330 core
uniform sampler1D uColorMap;
uniform float uMapSize;

in float vT;
in vec4 vColor;
out vec4 fragColor;

void main() {
  if (vT >= 0.0)
    fragColor = vec4(texture(uColorMap, (clamp(vT, 0.0, 1.0) * (uMapSize - 1.0) + 0.5) / uMapSize).rgb, 1.0);
  else
    fragColor = vColor;
}
