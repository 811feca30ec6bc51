#version 330 core
// Colour of the face's tet through the colour map, lit by a light at the
// camera (Lambert + ambient + a little Blinn-Phong highlight, computed in
// linear light), with the face's edges drawn over it from the barycentric
// coordinates (Baerentzen et al., "Single-pass wireframe rendering"): lines
// of constant width in pixels, anti-aliased, and no depth fighting with the
// faces since they are part of them.
uniform sampler1D uColorMap;
uniform float uMapSize;
uniform vec2 uRange;        // value at t = 0 and t = 1
uniform vec4 uNoValueColor; // a tet without a value
uniform vec3 uLight;        // unit vector towards the light, view space
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
uniform vec4 uEdgeColor;
uniform float uEdgeWidth;  // pixels; 0: no wireframe
uniform float uEdgeFade;   // faces thinner than this (pixels) lose their edges gradually

in vec3 vPosition;
flat in vec3 vNormal;
flat in float vValue;
in vec3 vBarycentric;
out vec4 fragColor;

vec3 toLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
vec3 toSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  vec3 base;
  if (vValue > 1.0e38) {
    base = uNoValueColor.rgb;
  } else {
    float t = clamp((vValue - uRange.x) / (uRange.y - uRange.x), 0.0, 1.0);
    base = texture(uColorMap, (t * (uMapSize - 1.0) + 0.5) / uMapSize).rgb;
  }
  // Two-sided: the side that faces the eye is lit.
  vec3 toEye = normalize(-vPosition);
  vec3 n = normalize(vNormal);
  if (dot(n, toEye) < 0.0)
    n = -n;
  float diffuse = max(dot(n, uLight), 0.0);
  float highlight = pow(max(dot(n, normalize(uLight + toEye)), 0.0), uShininess);
  vec3 lit = toLinear(base) * (uAmbient + uDiffuse * diffuse) + vec3(uSpecular * highlight);
  vec3 color = toSrgb(lit);

  if (uEdgeWidth > 0.0) {
    // Distance to each edge in pixels: barycentric coordinate over its
    // screen-space rate of change.
    vec3 rate = max(fwidth(vBarycentric), vec3(1.0e-6));
    vec3 pixels = vBarycentric / rate;
    float d = min(pixels.x, min(pixels.y, pixels.z));
    float coverage = 1.0 - smoothstep(0.5 * uEdgeWidth - 0.5, 0.5 * uEdgeWidth + 0.5, d);
    // The face's smallest height on screen is about 1 / the largest rate.
    float height = 1.0 / max(rate.x, max(rate.y, rate.z));
    float fade = uEdgeFade > 0.0 ? smoothstep(0.25 * uEdgeFade, uEdgeFade, height) : 1.0;
    color = mix(color, uEdgeColor.rgb, coverage * fade * uEdgeColor.a);
  }
  fragColor = vec4(color, 1.0);
}
