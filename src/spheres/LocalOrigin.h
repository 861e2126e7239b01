// ParaViz core: the local origin that keeps far-off data precise on a float GPU.
#ifndef paraviz_LocalOrigin_h
#define paraviz_LocalOrigin_h

#include <array>

namespace paraviz
{

/**
 * The local origin of a frame (model coordinates) for drawing float positions p - O: the
 * camera's focal point in model coordinates rounded to a multiple of Q = 2^(floor(log2 d) + 3) for
 * the camera's extent d (a power of two, 4d < Q <= 8d); 0 while the focal point lies within Q/2 of
 * the model origin (so data near the origin keeps its own coordinates), and 0 for an extent that
 * is not positive and finite. The extent is how far the view reaches across from the focal point
 * (the VTK adapter passes the view's half-height at the focal distance, at most the distance: a
 * far camera with a narrow view angle needs the precision of the small region it shows). Inputs:
 * the focal point in model coordinates and the extent only, so every rank gets the same origin and
 * the same floats for a point; it changes only when the focal point moves by about Q or the extent
 * by a factor of 2, so a local copy of the points is remade rarely. Visible points then lie within
 * about Q of the origin, and their float coordinates relative to it are as precise as at the model
 * origin.
 */
std::array<double, 3> LocalOrigin(const std::array<double, 3>& focalModel, double distance);

} // namespace paraviz

#endif
