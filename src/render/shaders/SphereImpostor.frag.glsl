#version 330 core
flat in vec4 vGeo;
flat in vec4 vDepth;
flat in vec3 vColor;
uniform vec2 uViewport;
uniform float uPixel;    // perspective: tan per pixel; parallel: world units per pixel
uniform int uParallel;
uniform float uDepthA;   // perspective: far/(far-near); parallel: 1/(far-near)
uniform int uClip;       // 1: keep only first hits inside the owned region (SetClipRegion)
uniform vec3 uRight;     // camera axes, world components
uniform vec3 uUp;
uniform vec3 uForward;
uniform float uFocalDistance;
uniform vec3 uClipLo;    // owned region relative to the focal point, lo <= x < hi
uniform vec3 uClipHi;
layout(location = 0) out vec4 fragColor;

// The pixel's ray as X(delta) = P + delta * Dw, world axes, relative to the focal point, delta =
// depth minus focal distance. P and Dw depend on the pixel and the uniforms only (the same for
// every sphere on every rank); delta is the hit's. True when the hit lies in the owned region.
bool InOwnedRegion(vec2 w, float delta)
{
  vec2 uv = (w - 0.5 * uViewport) * uPixel;
  vec3 lateral = uv.x * uRight + uv.y * uUp;
  vec3 P = uParallel != 0 ? lateral : uFocalDistance * lateral;
  vec3 Dw = uParallel != 0 ? uForward : lateral + uForward;
  vec3 X = P + delta * Dw;
  return all(greaterThanEqual(X, uClipLo)) && all(lessThan(X, uClipHi));
}
void main()
{
  vec2 w = gl_FragCoord.xy;
  vec3 D;
  vec3 q;
  if (uParallel != 0)
  {
    D = vec3(0.0, 0.0, -1.0);
    q = vec3(uPixel * (w - vGeo.xy), 0.0);
  }
  else
  {
    D = normalize(vec3((w - 0.5 * uViewport) * uPixel, -1.0));
    q = vec3(vGeo.z * uPixel * (w - vGeo.xy), vGeo.w);
  }
  float r = vDepth.z;
  float b = dot(q, D);
  float c = dot(q, q) - r * r;
  float disc = b * b - c;
  if (disc < 0.0)
  {
    discard;
  }
  float s = -b - sqrt(disc);
  vec3 H = q + s * D;
  float dn = vDepth.x - H.z; // distance of the hit beyond the near plane
  if (dn < 0.0)
  {
    discard;
  }
  float z;
  if (uParallel != 0)
  {
    z = dn * uDepthA;
  }
  else
  {
    z = uDepthA * dn / (vDepth.y - H.z);
  }
  if (z >= 1.0)
  {
    discard;
  }
  // The first hit alone decides: outside the region the sphere leaves this pixel to the others
  // (never its back hit, which the box owning the first hit hides).
  if (uClip != 0 && !InOwnedRegion(w, vDepth.w - H.z))
  {
    discard;
  }
  vec3 N = H / r;
  float ndl = max(dot(N, -D), 0.0);
  vec3 color = vColor * (0.25 + 0.75 * ndl) + vec3(0.35 * pow(ndl, 40.0));
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
  gl_FragDepth = z;
}
