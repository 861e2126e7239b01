#version 330 core
layout(location = 0) in vec4 aRect;
layout(location = 1) in vec4 aGeo;
layout(location = 2) in vec4 aDepth;
layout(location = 3) in vec4 aColor;
uniform vec2 uViewport;
uniform int uPoints;
flat out vec4 vGeo;
flat out vec4 vDepth;
flat out vec3 vColor;
void main()
{
  if (uPoints != 0)
  {
    // A square point sprite around the rectangle (one pixel larger against size rounding).
    vec2 center = 0.5 * (aRect.xy + aRect.zw);
    gl_Position = vec4(center / uViewport * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = max(aRect.z - aRect.x, aRect.w - aRect.y) + 1.0;
  }
  else
  {
    // Instanced triangle strip: corner c of the rectangle.
    int c = gl_VertexID & 3;
    vec2 corner = vec2((c & 1) != 0 ? aRect.z : aRect.x, (c & 2) != 0 ? aRect.w : aRect.y);
    gl_Position = vec4(corner / uViewport * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
  }
  vGeo = aGeo;
  vDepth = aDepth;
  vColor = aColor.rgb;
}
