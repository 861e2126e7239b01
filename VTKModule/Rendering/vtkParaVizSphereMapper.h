/**
 * @class   vtkParaVizSphereMapper
 * @brief   Draws every point of its input as a ray-cast sphere (impostor) with true depth.
 *
 * Input: a vtkPolyData or a composite dataset of vtkPolyData leaves (what ParaView's geometry
 * representation delivers); every point is a sphere (cells are ignored), the leaves are merged.
 * Each sphere is one camera-facing triangle around its projected silhouette; the fragment shader
 * intersects the pixel's ray with the sphere and writes the first hit's colour (ParaView's
 * colouring: solid, by array through the lookup table, categorical), normal (lighting) and depth
 * (gl_FragDepth), so touching spheres intersect as spheres do and depth compositing (ZBuffer,
 * IceT) is exact. Built on VTK's vtkOpenGLSphereMapper (its shaders, with the changes below).
 * Parts of a sphere in front of the near plane or behind the far plane are discarded.
 *
 * Radius: the point array RadiusArrayName when set and present, else the constant Radius.
 * Radii that are zero, negative, NaN or infinite are refused: the mapper reports an error
 * naming the array and the number of bad values (once per data change) and draws nothing. In a
 * parallel view the refusal is collective (vtkParaVizSphereRepresentation counts the bad radii
 * over all ranks and sets RefuseAll on every rank), so the image does not depend on which box
 * holds the bad atom.
 *
 * Box clip (SetClipRegion, for exact compositing of spheres that straddle box faces, same rule
 * as the core renderer's paraviz::SphereRenderer::SetClipRegion): a fragment is kept only where
 * the ray's FIRST hit X satisfies lo <= X < hi on every axis (model coordinates). X is computed
 * in float relative to the local origin (below) from the sphere's own inputs only, and the
 * planes are rounded once, float(plane - origin) in double, so every rank holding a sphere
 * (owner or ghost copy) computes the same X and compares it with the same planes: each first
 * hit is kept by exactly one rank's region.
 *
 * Far from the origin: the GPU gets float positions relative to a local origin O, p - O taken
 * in double on the CPU, and O is folded into the model-view matrix in double (view x actor x
 * T(O), rounded to float once), so a system at 1e9 renders as at the origin. O depends on the
 * camera only (paraviz::LocalOriginOf, the rule of src/spheres/LocalOrigin.h that
 * vtkParaVizPointGaussianMapper uses too: the focal point rounded to a multiple of a power of two
 * Q of 4 to 8 x the view's extent, paraviz::VisibleExtent; 0 while the focal point is within Q/2
 * of the origin), so it
 * is the same on every rank; the local copy of the points (12 bytes a sphere) is rebuilt when O or
 * the input changes. VTK's own VBO shift-scale is off (vtkOpenGLSphereMapper's shaders ignore it).
 * With VTK clipping planes on the mapper (vtkMapper::AddClippingPlane) the
 * origin stays 0, as VTK applies those planes to the VBO's coordinates.
 *
 * GetBounds() includes the radii (centers +- largest radius), so IceT's per-rank image bounds
 * and the renderer's clipping range contain whole spheres.
 */
#ifndef vtkParaVizSphereMapper_h
#define vtkParaVizSphereMapper_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array> // for std::array

class vtkOpenGLRenderWindow;
class vtkPolyData;

class PARAVIZRENDERING_EXPORT vtkParaVizSphereMapper : public vtkMapper
{
public:
  static vtkParaVizSphereMapper* New();
  vtkTypeMacro(vtkParaVizSphereMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Point array holding each sphere's radius (any numeric type, first component). nullptr or
  /// an array the data does not have: every sphere gets Radius. Default nullptr.
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);
  ///@}

  ///@{
  /// Radius of every sphere when no radius array is used (world units). Default 1.
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * The box clip (see the class description): region = {xlo,xhi,ylo,yhi,zlo,zhi}, usually
   * paraviz::Decomposition::OwnedRegion(box) (+-inf on domain-boundary faces). Off by default.
   * A NaN bound is refused (returns false, previous state kept).
   */
  bool SetClipRegion(const double region[6]);
  void RemoveClipRegion();
  /// True when a clip region is set (then region is filled).
  bool GetClipRegion(double region[6]) const;
  /**
   * The clip region's coordinates when they are not the model's: g = toGrid (x - origin), a
   * parallelepiped grid's fractional coordinates (paraviz::Decomposition::ToGrid; toGrid row
   * major, 9 values). Without it (default, RemoveClipGrid) the region is in model coordinates.
   */
  void SetClipGrid(const double toGrid[9], const double origin[3]);
  void RemoveClipGrid();
  ///@}

  ///@{
  /**
   * Occlusion culling: each render first draws the spheres the previous render found visible,
   * reads the depth back, and draws of the others only those not wholly hidden behind it
   * (paraviz::SphereHidden, src/spheres/SphereCulling.h). The image is the same as drawing all
   * spheres. It pays where a shader that writes its depth costs the most, a software rasterizer
   * (llvmpipe shades every fragment of such a shader); on a GPU the depth reads and the CPU test
   * may cost more than they save (not measured). CullingOff, CullingOn, or CullingAuto (the
   * default): on when the OpenGL renderer is Mesa's llvmpipe, softpipe or SWR. Left out in any mode
   * for selection, translucency, VTK clipping planes and multisampling.
   */
  enum
  {
    CullingOff = 0,
    CullingOn = 1,
    CullingAuto = 2
  };
  vtkSetClampMacro(OcclusionCulling, int, CullingOff, CullingAuto);
  vtkGetMacro(OcclusionCulling, int);
  void OcclusionCullingOn() { this->SetOcclusionCulling(CullingOn); }
  void OcclusionCullingOff() { this->SetOcclusionCulling(CullingOff); }
  ///@}

  /// True when the last render culled (the mode allowed it and nothing excluded it).
  bool GetLastRenderCulled() const;

  /// Spheres the last render drew (after occlusion culling) and spheres it had.
  vtkIdType GetNumberOfDrawnSpheres() const;
  vtkIdType GetNumberOfSpheres() const;

  /**
   * How many times the sphere buffers (positions, radii and the colours mapped through the
   * lookup table) have been built: once per change of the data, the colouring or the local
   * origin, not once per frame.
   */
  int GetNumberOfBufferBuilds() const;
  /// How many times the colours have been mapped through the lookup table (a new local origin
  /// rebuilds the buffers with the colours mapped before).
  int GetNumberOfColorMappings() const;
  /// How many of those mapped one-component integer scalars through their distinct values (the
  /// table maps each distinct value once, src/spheres/DistinctValues.h: the same colours).
  int GetNumberOfDistinctValueMappings() const;
  /// Whether integer scalars are mapped through their distinct values (default on; off maps every
  /// value through the table, vtkMapper's way, for comparison). Changing it maps the colours again.
  void SetColorsByDistinctValues(bool on);
  bool GetColorsByDistinctValues() const;

  /// When Render last drew (a vtkTimeStamp's value, 0 before the first render): a frame's
  /// statistics count GetNumberOfDrawnSpheres() only for the mappers that drew in that frame.
  vtkMTimeType GetLastRenderTime() const;

  /**
   * Largest radius of the current input (0 when there is nothing to draw or the radii were
   * refused). Prepares the input (merge, radius check) if it changed.
   */
  double GetLargestRadius();

  /// True when the last input was refused for bad radii (see the class description).
  bool GetRadiiRefused();

  /**
   * Radii of `data` (a dataset or the leaves of a composite one, by this mapper's
   * RadiusArrayName / Radius) that are zero, negative, NaN or infinite; `total` gets the number
   * of spheres. Ghost copies (vtkGhostType DUPLICATEPOINT) are left out, so that sums over the
   * ranks count every atom once. What the mapper would refuse, for a caller to decide over all
   * ranks.
   */
  vtkIdType CountBadRadii(vtkDataObject* data, vtkIdType& total);

  /// When on, the mapper draws nothing and says nothing (some rank's radii were refused and the
  /// caller reported it); off (the default) it checks its own input. Default false.
  vtkSetMacro(RefuseAll, bool);
  vtkGetMacro(RefuseAll, bool);

  /// Whether the mapper reports the bad radii it refuses (an error, once per data change). Off
  /// when a caller checks them over all ranks and reports them itself (the representation).
  /// Default true.
  vtkSetMacro(ReportBadRadii, bool);
  vtkGetMacro(ReportBadRadii, bool);

  /// Bounds of the spheres (centers +- largest radius).
  double* GetBounds() override;

  /**
   * Bounds of the spheres that can show anything to an eye at `eye` (model coordinates): a
   * sphere that contains the eye has no first hit in front of it and draws nothing (see the
   * class description), so it is left out. Only outsized spheres
   * (radius over 1/8 of the centres' bounding diagonal, listed once per data change) are tested,
   * the others are covered by the centres' bounds grown by their largest radius, so a frame
   * costs nothing for ordinary data. For the clipping range: one radius of 1e8 around an eye
   * inside the system would otherwise push the near plane (far / 1000) past every atom.
   * False when nothing is drawn.
   */
  bool GetBoundsSeenFrom(const double eye[3], double bounds[6]);
  void GetBounds(double bounds[6]) override { this->vtkAbstractMapper3D::GetBounds(bounds); }

  void Render(vtkRenderer* ren, vtkActor* act) override;
  /**
   * vtkMapper's test of the colours (direct RGBA scalars with alpha below 255, a lookup table
   * whose opacity mapping gives the scalars an alpha below 1) on the merged polydata the
   * impostors draw: vtkMapper's own reads a vtkDataSet input only, and ParaView delivers a
   * composite dataset, so per-atom opacity would be drawn as opaque.
   */
  bool HasOpaqueGeometry() override;
  bool HasTranslucentPolygonalGeometry() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkParaVizSphereMapper();
  ~vtkParaVizSphereMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The merged, checked polydata to draw (with a float radius array), rebuilt only when the
  /// input or the radius settings changed; nullptr when there is nothing to draw.
  vtkPolyData* Prepare();
  /// OcclusionCulling's answer for this window (Auto: a software rasterizer).
  bool CullingWanted(vtkOpenGLRenderWindow* window);
  /// The occlusion-culled draw of one render (see the .cxx); false: not used, nothing drawn.
  bool DrawCulled(vtkRenderer* ren, vtkActor* act, vtkPolyData* drawn,
                  const std::array<double, 3>& origin);

  char* RadiusArrayName = nullptr;
  double Radius = 1.0;
  bool RefuseAll = false;
  bool ReportBadRadii = true;
  bool Clip = false;
  double ClipRegion[6] = { 0, 0, 0, 0, 0, 0 };
  bool ClipGrid = false;
  double ClipToGrid[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double ClipGridOrigin[3] = { 0, 0, 0 };
  int OcclusionCulling = CullingAuto;

private:
  /// HasOpaqueGeometry's test of the colours of `prepared` (true for null).
  bool ColorsAreOpaque(vtkPolyData* prepared);
  vtkParaVizSphereMapper(const vtkParaVizSphereMapper&) = delete;
  void operator=(const vtkParaVizSphereMapper&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
