/**
 * @class   vtkParaVizSphereImpostorMapper
 * @brief   The polydata impostor mapper that vtkParaVizSphereMapper drives (private to it).
 *
 * One vtkPolyData input with a float radius array: vtkOpenGLSphereMapper with ParaViz's geometry
 * shader (a camera-facing triangle whose incircle is the sphere's silhouette), the hit and box-clip
 * fragment code, the clip uniforms, the per-pixel sides of faces seen edge-on, flat per-sphere
 * inputs, the specular terms left out for a material without specular, and indexed draws of a
 * subset of the spheres (occlusion culling). The shaders and their rationale are in the .cxx.
 */
#ifndef vtkParaVizSphereImpostorMapper_h
#define vtkParaVizSphereImpostorMapper_h

#include <vtkOpenGLSphereMapper.h>
#include <vtkShader.h>
#include <vtk_glew.h>

#include <array>
#include <cstdint>
#include <map>
#include <vector>

class vtkActor;
class vtkMatrix4x4;
class vtkOpenGLHelper;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

class vtkParaVizSphereImpostorMapper : public vtkOpenGLSphereMapper
{
public:
  static vtkParaVizSphereImpostorMapper* New();
  vtkTypeMacro(vtkParaVizSphereImpostorMapper, vtkOpenGLSphereMapper);

  bool Clip = false;
  double ClipRegion[6] = { 0, 0, 0, 0, 0, 0 };
  /// Model -> the clip region's coordinates: g = ToGrid (x - GridOrigin) (identity: model).
  double ToGrid[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double GridOrigin[3] = { 0, 0, 0 };
  /// The model point that local (VBO) coordinate 0 stands for (see paraviz::LocalOriginOf).
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };
  /// True when the current shader was built for a material without specular.
  bool BuiltWithoutSpecular = false;
  /// The spheres (point indices) the next Render draws; nullptr: all of them.
  const std::vector<std::uint32_t>* Subset = nullptr;
  /// How many times the buffers (positions, radii, mapped colours) were built, and how many
  /// times the colours were mapped through the lookup table.
  int BufferBuilds = 0;
  int ColorMappings = 0;

  /// Modified by the owner whenever it sets this mapper's colouring (vtkMapper::ShallowCopy).
  vtkTimeStamp ColoringTime;

  /**
   * vtkMapper's, but the colours of the last call are handed out again when they would come out
   * the same: the same scalar array unmodified, the same alpha, and neither the colouring
   * (ColoringTime) nor the lookup table modified since (a new input alone modifies this mapper). A
   * new local copy of the points (another local origin, see paraviz::LocalOriginOf) rebuilds the
   * buffers but does not map millions of scalars again.
   */
  vtkUnsignedCharArray* MapScalars(vtkDataSet* input, double alpha, int& cellFlag) override;
  using vtkOpenGLSphereMapper::MapScalars;

  /// Map one-component integer scalars through their distinct values (src/spheres/
  /// DistinctValues.h): the table maps each distinct value once. On by default; off maps every
  /// value through the table (vtkMapper's way), for comparison.
  bool ColorsByDistinctValues = true;
  /// How many of the ColorMappings went through the distinct values.
  int DistinctValueMappings = 0;

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkParaVizSphereImpostorMapper();

  void GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                         vtkActor* act) override;

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override;

  /// Also when the material's specular turns zero or non-zero (the shader then leaves the
  /// specular terms out or has them).
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  /**
   * The faces of the clip region a viewer sees edge-on, decided per pixel (paraviz::PixelSide):
   * the eye (model coordinates, in double) exactly on a face's plane, or a parallel projection
   * along it. paravizSide[f] = (A, B, C, 1) for such a face f, (0, 0, 0, 0) otherwise.
   */
  void SetPixelSideUniforms(vtkShaderProgram* program, vtkRenderer* ren, vtkActor* act,
                            vtkMatrix4x4* localToView);

  /// A model vector / point in the clip region's coordinates.
  std::array<double, 3> GridVector(const double v[3]) const;
  std::array<double, 3> GridPoint(const double x[3]) const;

  /**
   * The clip uniforms: view coordinates -> the region's coordinates relative to those of the
   * local origin (ToGrid times the inverse of localToView, computed in double and rounded
   * once; without a grid, local coordinates: model minus LocalOrigin), and the region's planes
   * as float(plane - the local origin's coordinate). Only the camera, the actor, the origin
   * (itself a function of the camera), the grid and the region enter, so every rank gets the
   * same floats.
   */
  void SetClipUniforms(vtkShaderProgram* program, vtkMatrix4x4* localToView);

  /// vtkOpenGLSphereMapper's, counted in BufferBuilds.
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;

  /**
   * vtkOpenGLSphereMapper's buffers without its two copies: it copies the colours (RGBA bytes)
   * and the radii (floats) into new arrays of the same layout before uploading them; here the
   * mapped colours and the radius array themselves go to the buffers (VTK uploads an array of
   * the buffer's layout as it is, and again only when the array was modified since). Falls back
   * to the superclass for any other layout (a constant colour or radius).
   */
  void CreateVBO(vtkPolyData* poly, vtkIdType numPts, unsigned char* colors, int colorComponents,
                 vtkIdType nc, float* sizes, vtkIdType ns, vtkRenderer* ren) override;

  /// All points (vtkOpenGLSphereMapper's glDrawArrays), or only Subset's, as indexed points.
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

private:
  /// vtkMapper::MapScalars for one-component integer scalars of a dense span through their
  /// distinct values; nullptr (nothing changed) where that does not apply.
  vtkUnsignedCharArray* MapDistinctValues(vtkDataSet* input, vtkAbstractArray* scalars,
                                          double alpha);

  GLuint SubsetBuffer = 0;
  /// What the colours of the last MapScalars were made from.
  vtkAbstractArray* MappedScalars = nullptr;
  vtkMTimeType MappedScalarsTime = 0;
  vtkMTimeType MappedColoringTime = 0;
  vtkMTimeType MappedTableTime = 0;
  double MappedAlpha = -1;
  int MappedCellFlag = 0;

  vtkParaVizSphereImpostorMapper(const vtkParaVizSphereImpostorMapper&) = delete;
  void operator=(const vtkParaVizSphereImpostorMapper&) = delete;
};

#endif
