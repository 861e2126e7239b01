
  float sphereR = radiusVCVSOutput;
  vec3 sphereC = centerVCVSOutput;
  vec3 hitVC;
  if (cameraParallel != 0)
  {
    vec2 w = vertexVC.xy - sphereC.xy;
    float s2 = sphereR * sphereR - dot(w, w);
    if (s2 < 0.0)
    {
      discard;
    }
    hitVC = vec3(vertexVC.xy, sphereC.z + invertedDepth * sqrt(s2));
  }
  else
  {
    vec3 D = vertexVC.xyz * inversesqrt(dot(vertexVC.xyz, vertexVC.xyz));
    float b = dot(D, sphereC);
    vec3 w = sphereC - b * D;
    float s2 = sphereR * sphereR - dot(w, w);
    if (s2 < 0.0)
    {
      discard;
    }
    hitVC = (b - invertedDepth * sqrt(s2)) * D;
  }
  vec3 normalVCVSOutput = (hitVC - sphereC) / sphereR;
  vertexVC.xyz = hitVC;
  if (paravizClip != 0)
  {
    vec3 X = vec3(dot(paravizToLocal0, hitVC), dot(paravizToLocal1, hitVC),
      dot(paravizToLocal2, hitVC)) + paravizToLocalT;
    bvec3 below = lessThan(X, paravizClipLo);
    bvec3 above = greaterThanEqual(X, paravizClipHi);
    // A face seen edge-on is decided by the pixel alone (paraviz::PixelSideFaces).
    for (int a = 0; a < 3; ++a)
    {
      vec4 lo = paravizSide[2 * a];
      vec4 hi = paravizSide[2 * a + 1];
      below[a] = lo.w != 0.0 ? dot(lo.xy, gl_FragCoord.xy) + lo.z < 0.0 : below[a];
      above[a] = hi.w != 0.0 ? dot(hi.xy, gl_FragCoord.xy) + hi.z >= 0.0 : above[a];
    }
    if (any(below) || any(above))
    {
      discard;
    }
  }
  normalVCVSOutput *= invertedDepth;
  vec4 pos = VCDCMatrix * vertexVC;
  float zNDC = pos.z / pos.w;
  if (zNDC < -1.0 || zNDC > 1.0)
  {
    discard;
  }
  gl_FragDepth = 0.5 * zNDC + 0.5;
