//VTK::System::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
layout(points) in;
layout(triangle_strip, max_vertices = 3) out;
uniform int cameraParallel;
uniform mat4 VCDCMatrix;
in float radiusVCVSOutput[];
out float radiusVCGSOutput;
out vec4 vertexVCGSOutput;
out vec3 centerVCGSOutput;
//VTK::Clip::Dec
//VTK::Picking::Dec
void main()
{
  int i = 0;
  vec4 center = gl_in[0].gl_Position;
  float r = radiusVCVSOutput[0];
  vec4 across = vec4(1.0, 0.0, 0.0, 0.0);
  vec4 up = vec4(0.0, 1.0, 0.0, 0.0);
  float grow = 1.0;
  if (cameraParallel == 0)
  {
    float d = length(center.xyz);
    if (d <= r)
    {
      return;
    }
    vec3 dir = -center.xyz / d;
    up = vec4(normalize(cross(dir, vec3(1.0, 0.0, 0.0))), 0.0);
    across = vec4(cross(up.xyz, dir), 0.0);
    grow = d / sqrt(max(d * d - r * r, 1.0e-6 * d * d));
  }
  // An equilateral triangle whose incircle has radius s: corners at 2s from the center. Every
  // output is written before each EmitVertex (GLSL leaves them undefined after it), the
  // per-sphere ones the same for the three corners.
  float s = grow * r;
  vec4 corner[3];
  corner[0] = center + s * (-1.7320508 * across - up);
  corner[1] = center + s * (1.7320508 * across - up);
  corner[2] = center + s * (2.0 * up);
  for (int k = 0; k < 3; ++k)
  {
    //VTK::PrimID::Impl
    //VTK::Clip::Impl
    //VTK::Color::Impl
    //VTK::Picking::Impl
    radiusVCGSOutput = r;
    centerVCGSOutput = center.xyz / center.w;
    vertexVCGSOutput = corner[k];
    gl_Position = VCDCMatrix * corner[k];
    EmitVertex();
  }
  EndPrimitive();
}
