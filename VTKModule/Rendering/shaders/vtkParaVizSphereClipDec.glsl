uniform int paravizClip;
uniform vec3 paravizToLocal0;
uniform vec3 paravizToLocal1;
uniform vec3 paravizToLocal2;
uniform vec3 paravizToLocalT;
uniform vec3 paravizClipLo;
uniform vec3 paravizClipHi;
uniform vec4 paravizSide[6];
//VTK::Normal::Dec