/**
 * @class   vtkParaVizSphereRepresentation
 * @brief   Geometry representation drawing every point as a ray-cast sphere ("ParaViz Spheres").
 *
 * A vtkGeometryRepresentationWithFaces (as ParaView's Surface representation, so colouring, lookup
 * tables, opacity, lighting properties work as for any ParaView representation) whose mappers are
 * vtkParaVizSphereMapper: every point of the data is a sphere with true silhouette, normal and
 * depth. It is the "ParaViz Spheres" entry of the Representation combo box
 * (Plugin/ParaVizRepresentations.xml extends ParaView's GeometryRepresentation with it). The radius
 * comes from a point array (SetSphereRadiusArray, "radius" by default when the data has it) or is
 * the constant SetSphereRadius. Bad radii (zero, negative, NaN, infinite) are refused by the mapper
 * with an error naming the array and the count. No LOD (decimation would drop spheres).
 *
 * In the ParaViz Render View, on a rank whose point data carries ghost atoms (VTK's ghost array,
 * vtkDataSetAttributes::GhostArrayName()) and ParaViz decomposition metadata
 * (vtkParaVizMetadata.h), the spheres are clipped to the rank's owned region
 * (paraviz::Decomposition::OwnedRegion of its box; see vtkParaVizSphereMapper::SetClipRegion):
 * each visible sphere point is then drawn by exactly one rank and every compositor is exact for
 * spheres that straddle box faces. Without ghosts a clip would leave holes, so whole spheres are
 * drawn. In any other view nothing is clipped.
 */
#ifndef vtkParaVizSphereRepresentation_h
#define vtkParaVizSphereRepresentation_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"

class vtkParaVizSphereMapper;
class vtkParaVizSpherePoints;

class PARAVIZRENDERING_EXPORT vtkParaVizSphereRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkParaVizSphereRepresentation* New();
  vtkTypeMacro(vtkParaVizSphereRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Point array of the radii; a name the data does not have (or nullptr) uses SphereRadius.
  void SetSphereRadiusArray(const char* name);

  /// Radius of every sphere when no radius array is used (world units).
  void SetSphereRadius(double radius);

  /// The mappers' occlusion culling (vtkParaVizSphereMapper::SetOcclusionCulling: 0 off, 1 on,
  /// 2 auto, the default: on with a software rasterizer): the same image, far fewer spheres
  /// shaded in dense systems.
  void SetSphereOcclusionCulling(int mode);

  /// LOD is always suppressed (decimated points would drop spheres).
  void SetSuppressLOD(bool) override {}

  /// No-op: the sphere mappers have no selection id arrays. vtkGeometryRepresentation's version
  /// casts the mapper to vtkCompositePolyDataMapper2 unchecked; vtkPVRenderView::PostSelect
  /// calls it on every representation of the view after a hardware selection, so with the
  /// plugin loaded every selection (of any representation) crashed there.
  void SetArrayIdNames(const char*, const char*) override {}

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
                         vtkInformation* outInfo) override;

  /**
   * The superclass's shallow copy of the input, through the points the sphere mappers draw
   * (vtkParaVizSpherePoints, in the .cxx): a polydata's points and point data without its cells,
   * and the vtkProcessId point array that ParaView's geometry filter would add in parallel, made
   * as a ParaViz range array. What ParaView then does on every data update gets cheap: the bounds
   * are the points' (cached by vtkPoints, instead of a pass over the cells), and the data
   * information of the represented data ranges vtkProcessId in one pass (vtkParaVizRangeArrays.h;
   * VTK's two passes over it were 8 % of the first image of 16.7 M atoms).
   * vtkMultiSliceRepresentation inserts its filter the same way.
   */
  vtkAlgorithmOutput* GetInternalOutputPort(int port, int conn) override;
  using Superclass::GetInternalOutputPort;

  /// True when the last render clipped this rank's spheres to its owned region.
  vtkGetMacro(Clipping, bool);

protected:
  vtkParaVizSphereRepresentation();
  ~vtkParaVizSphereRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// Sets or removes the mappers' box clip for the delivered `data` (see class description).
  void UpdateClip(vtkDataObject* data);

  /**
   * The bounds the view resets the camera and the clipping range to (after the superclass's
   * REQUEST_UPDATE, into VisibleDataBounds and the view's geometry bounds): the bounds of the
   * visible blocks' points, which the sphere mappers draw, every one. vtkGeometryRepresentation
   * reports the bounds of the cells (vtkPolyData::GetCellsBounds), empty for points without
   * vertex cells: the camera then missed every sphere. The same bounds where every point is a
   * vertex, as the ParaViz readers and partition filter deliver. Cheap on every data update:
   * vtkPoints caches its bounds (ParaView's data information has computed them already).
   */
  void ComputeSphereCentreBounds();

  /**
   * The superclass's, then the collective radius check: the bad radii of this rank's input are
   * summed over the ranks (two MPI_Allreduces of one number; every rank's representation runs
   * its RequestData in the same data update), rank 0 reports the total once, and every rank's
   * mappers refuse (RefuseAll) when it is not 0: one bad radius anywhere blanks the spheres
   * everywhere, as it does on one rank, instead of only the box that holds it.
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  bool InParaVizView = false;
  bool Clipping = false;
  vtkParaVizSpherePoints* SpherePoints = nullptr;

private:
  vtkParaVizSphereRepresentation(const vtkParaVizSphereRepresentation&) = delete;
  void operator=(const vtkParaVizSphereRepresentation&) = delete;

  vtkParaVizSphereMapper* SphereMapper(vtkMapper* mapper);
};

#endif
