// vtkParaVizSphereMapper's occlusion culling (src/spheres/SphereCulling.h) in a plain VTK window:
// the image must be the one drawn without culling, pixel for pixel, while culling must leave most
// spheres of a dense system undrawn.
//
//   TestParaVizSphereCulling [out-prefix]
//
// Scene: 27,000 overlapping spheres (a jittered 30^3 lattice, radii 0.55-0.75 of the spacing,
// colours by a categorical array). Cameras, each rendered as a short camera path (3 frames, the
// first without a previous frame's visible set): outside and oblique, along an axis, parallel
// projection, the eye inside the system, the system 1e6 away from the origin (local origin),
// and with a box clip region, after a window resize (310 x 250: RGB rows that are not a
// multiple of 4 bytes) and in a part viewport. For each frame the image with OcclusionCulling on
// must equal the image with it off (0 differing pixels: a sphere left out fails the depth test
// at every pixel, so only the order of exactly equal depths could change the result, and there
// are none in a jittered system). The outside camera must draw fewer than half of the spheres.
// Camera-only frames must not rebuild the sphere buffers (nor map the colours again); a
// change of the table or of the colouring must; a new local origin rebuilds them with the colours
// mapped before. Integer scalars mapped through their distinct values give the image of every
// value mapped through the table (continuous and categorical tables). Auto culls exactly when the
// renderer is llvmpipe.
// Translucent spheres are drawn without culling (all drawn). Specular: 0 leaves the specular terms
// out of the shader; turning it on must change the image and turning it off again must give back
// the first image exactly. Needs an X display (GLX).
#include "vtkParaVizSphereMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr int Sites = 30;
constexpr int Width = 300;
constexpr int Height = 240;
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%-72s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  Failures += ok ? 0 : 1;
}

/// The jittered lattice with its origin at `offset`: spacing 1, radius array and a category.
vtkSmartPointer<vtkPolyData> MakeSystem(double offset)
{
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(7);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkIntArray> type;
  type->SetName("type");
  for (int k = 0; k < Sites; ++k)
  {
    for (int j = 0; j < Sites; ++j)
    {
      for (int i = 0; i < Sites; ++i)
      {
        double p[3] = { double(i), double(j), double(k) };
        for (double& x : p)
        {
          rng->Next();
          x += offset + 0.2 * (rng->GetValue() - 0.5);
        }
        points->InsertNextPoint(p);
        rng->Next();
        radius->InsertNextValue(0.55 + 0.2 * rng->GetValue());
        type->InsertNextValue((i + 2 * j + 3 * k) % 5);
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->GetPointData()->AddArray(radius);
  pd->GetPointData()->SetScalars(type);
  return pd;
}

std::vector<unsigned char> Capture(vtkRenderWindow* win)
{
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkUnsignedCharArray* px =
    vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(px->GetPointer(0), px->GetPointer(0) + px->GetSize());
}

int Differing(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size())
  {
    return -1;
  }
  int n = 0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3)
  {
    n += (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) ? 1 : 0;
  }
  return n;
}

void Save(vtkRenderWindow* win, const std::string& name)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(name.c_str());
  w->SetInputConnection(grab->GetOutputPort());
  w->Write();
}

struct View
{
  const char* Name;
  double Position[3];
  double Focal[3];
  bool Parallel;
};
} // namespace

int main(int argc, char* argv[])
{
  const std::string out = argc > 1 ? argv[1] : "";
  vtkNew<vtkRenderWindow> win;
  win->SetSize(Width, Height);
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  win->AddRenderer(ren);
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(5);
  lut->SetTableRange(0, 4);
  lut->Build();
  vtkNew<vtkParaVizSphereMapper> mapper;
  mapper->SetRadiusArrayName("radius");
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(0, 4);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  ren->AddActor(actor);
  vtkCamera* cam = ren->GetActiveCamera();
  const double c = 0.5 * (Sites - 1);
  const View views[] = {
    { "outside, oblique", { c + 35, c - 45, c + 25 }, { c, c, c }, false },
    { "along the x axis", { c + 60, c, c }, { c, c, c }, false },
    { "parallel projection", { c - 30, c - 40, c + 20 }, { c, c, c }, true },
    { "eye inside the system", { c + 0.5, c + 0.5, c + 0.5 }, { c + 8, c + 3, c + 2 }, false },
  };
  int frame = 0;
  for (double offset : { 0.0, 1e6 })
  {
    mapper->SetInputDataObject(MakeSystem(offset));
    for (const View& v : views)
    {
      double drawnFraction = 1;
      bool same = true;
      for (int f = 0; f < 3; ++f)
      {
        // A short path: the eye turns about the focal point by 4 degrees a frame.
        const double a = f * 4.0 * M_PI / 180;
        double p[3] = { v.Position[0] - v.Focal[0], v.Position[1] - v.Focal[1],
                        v.Position[2] - v.Focal[2] };
        const double x = p[0] * std::cos(a) - p[1] * std::sin(a);
        p[1] = p[0] * std::sin(a) + p[1] * std::cos(a);
        p[0] = x;
        cam->SetFocalPoint(v.Focal[0] + offset, v.Focal[1] + offset, v.Focal[2] + offset);
        cam->SetPosition(v.Focal[0] + p[0] + offset, v.Focal[1] + p[1] + offset,
                         v.Focal[2] + p[2] + offset);
        cam->SetViewUp(0, 0, 1);
        cam->SetParallelProjection(v.Parallel);
        cam->SetParallelScale(0.7 * Sites);
        cam->SetViewAngle(40);
        ren->ResetCameraClippingRange();
        mapper->OcclusionCullingOff();
        const std::vector<unsigned char> plain = Capture(win);
        mapper->OcclusionCullingOn();
        const std::vector<unsigned char> culled = Capture(win);
        const int diff = Differing(plain, culled);
        if (diff != 0)
        {
          std::printf("  %s, offset %g, frame %d: %d pixels differ\n", v.Name, offset, f, diff);
          same = false;
          if (!out.empty())
          {
            Save(win, out + "-culled-" + std::to_string(frame) + ".png");
          }
        }
        drawnFraction = double(mapper->GetNumberOfDrawnSpheres()) / mapper->GetNumberOfSpheres();
        ++frame;
      }
      Check(same,
            std::string("culling gives the same image: ") + v.Name +
              (offset ? ", 1e6 from the origin" : ""));
      std::printf("  drawn %.1f%% of the spheres in the last frame\n", 100 * drawnFraction);
      if (std::string(v.Name) == "outside, oblique")
      {
        Check(drawnFraction < 0.5, "culling draws fewer than half of the spheres (outside)");
      }
    }
  }
  // A box clip region (interior faces at 10 and 20 along x): the same with and without culling.
  mapper->SetInputDataObject(MakeSystem(0));
  cam->SetFocalPoint(c, c, c);
  cam->SetPosition(c + 35, c - 45, c + 25);
  cam->SetParallelProjection(false);
  ren->ResetCameraClippingRange();
  const double region[6] = { 10, 20, -1e30, 1e30, -1e30, 1e30 };
  mapper->SetClipRegion(region);
  mapper->OcclusionCullingOff();
  const std::vector<unsigned char> clipPlain = Capture(win);
  mapper->OcclusionCullingOn();
  Capture(win);
  const std::vector<unsigned char> clipCulled = Capture(win);
  Check(Differing(clipPlain, clipCulled) == 0, "culling gives the same image with a clip region");
  mapper->RemoveClipRegion();
  // A window resize (another aspect) and then a renderer viewport that is only part of the
  // window (split views, tiles): the first culled frame after each change starts from the
  // previous size's visible set and must still give the image without culling.
  bool resized = true;
  for (int step = 0; step < 2; ++step)
  {
    if (step == 0)
    {
      win->SetSize(Height + 70, Width - 50);
    }
    else
    {
      ren->SetViewport(0.15, 0.1, 0.8, 0.95);
    }
    mapper->OcclusionCullingOn();
    const std::vector<unsigned char> after = Capture(win);
    mapper->OcclusionCullingOff();
    const std::vector<unsigned char> plainAfter = Capture(win);
    const int diff = Differing(plainAfter, after);
    if (diff != 0)
    {
      std::printf("  %s: %d pixels differ\n", step == 0 ? "resized" : "part viewport", diff);
      resized = false;
    }
    resized = resized && after.size() == std::size_t(3) * win->GetSize()[0] * win->GetSize()[1];
  }
  Check(resized, "culling gives the same image after a resize and in a part viewport");
  ren->SetViewport(0, 0, 1, 1);
  win->SetSize(Width, Height);
  // Frames that change only the camera build the buffers once (colours mapped once), with the
  // mapper set up as ParaView sets it (InterpolateScalarsBeforeMapping on); a change of the
  // table or of the colouring still reaches the image.
  mapper->InterpolateScalarsBeforeMappingOn();
  const std::vector<unsigned char> before = Capture(win);
  const int builds = mapper->GetNumberOfBufferBuilds();
  for (int f = 0; f < 3; ++f)
  {
    cam->Azimuth(5);
    ren->ResetCameraClippingRange();
    Capture(win);
  }
  cam->Azimuth(-15);
  ren->ResetCameraClippingRange();
  Check(Capture(win) == before && mapper->GetNumberOfBufferBuilds() == builds,
        "camera-only frames build the buffers once (not once per frame)");
  lut->SetTableValue(0, 0.1, 0.9, 0.2);
  const std::vector<unsigned char> recoloured = Capture(win);
  mapper->ScalarVisibilityOff();
  const std::vector<unsigned char> plainColour = Capture(win);
  mapper->ScalarVisibilityOn();
  Check(Differing(before, recoloured) > 100 && Differing(recoloured, plainColour) > 100 &&
          mapper->GetNumberOfBufferBuilds() == builds + 2,
        "a table change and a colouring change each rebuild the buffers once");
  // Integer scalars map through their distinct values (the table maps each of the 5 once): the
  // same image as every value through the table, with this continuous table and with a
  // categorical one (indexed lookup of annotated values, ParaView's categorical colouring, one
  // annotation left out: its atoms take the NaN colour).
  {
    const int distinct = mapper->GetNumberOfDistinctValueMappings();
    const std::vector<unsigned char> viaDistinct = Capture(win);
    mapper->SetColorsByDistinctValues(false);
    const std::vector<unsigned char> viaTable = Capture(win);
    vtkNew<vtkLookupTable> categories;
    categories->SetNumberOfTableValues(4);
    categories->Build();
    categories->IndexedLookupOn();
    for (int t : { 4, 0, 2, 1 }) // type 3 has no annotation
    {
      categories->SetAnnotation(vtkVariant(t), std::to_string(t));
    }
    categories->SetNanColor(0.9, 0.9, 0.1, 1.0);
    mapper->SetLookupTable(categories);
    const std::vector<unsigned char> categoricalViaTable = Capture(win);
    mapper->SetColorsByDistinctValues(true);
    const std::vector<unsigned char> categoricalViaDistinct = Capture(win);
    std::printf("  distinct-value mappings %d -> %d; continuous: %d differing pixels, "
                "categorical: %d (%d from the continuous image)\n",
                distinct, mapper->GetNumberOfDistinctValueMappings(),
                Differing(viaDistinct, viaTable),
                Differing(categoricalViaDistinct, categoricalViaTable),
                Differing(categoricalViaTable, viaTable));
    Check(mapper->GetNumberOfDistinctValueMappings() > distinct &&
            Differing(viaDistinct, viaTable) == 0 &&
            Differing(categoricalViaDistinct, categoricalViaTable) == 0 &&
            Differing(categoricalViaTable, viaTable) > 100,
          "integer scalars through their distinct values: the table's colours exactly");
    mapper->SetLookupTable(lut);
    Capture(win);
  }
  // The system 1e6 from the origin, the focal point moved along the line of sight (the same view
  // up to the rounding of other local coordinates: a few hundred edge pixels): another local
  // origin, new buffers, the colours mapped before; back at the first focal point, the same
  // image.
  mapper->SetInputDataObject(MakeSystem(1e6));
  cam->SetFocalPoint(c + 1e6, c + 1e6, c + 1e6);
  cam->SetPosition(c + 35 + 1e6, c - 45 + 1e6, c + 25 + 1e6);
  ren->ResetCameraClippingRange();
  Capture(win); // the new data
  const std::vector<unsigned char> here = Capture(win);
  const int mappings = mapper->GetNumberOfColorMappings();
  const int rebuilt = mapper->GetNumberOfBufferBuilds();
  cam->SetFocalPoint(c - 4 * 35 + 1e6, c + 4 * 45 + 1e6, c - 4 * 25 + 1e6);
  const std::vector<unsigned char> moved = Capture(win);
  cam->SetFocalPoint(c + 1e6, c + 1e6, c + 1e6);
  const std::vector<unsigned char> back = Capture(win);
  std::printf("  builds %d -> %d, mappings %d -> %d, moved differs in %d pixels, back %d\n",
              rebuilt, mapper->GetNumberOfBufferBuilds(), mappings,
              mapper->GetNumberOfColorMappings(), Differing(here, moved), Differing(here, back));
  Check(mapper->GetNumberOfBufferBuilds() == rebuilt + 2 &&
          mapper->GetNumberOfColorMappings() == mappings && Differing(here, moved) < 1000 &&
          back == here,
        "a new local origin rebuilds the buffers without mapping the colours again");
  mapper->SetInputDataObject(MakeSystem(0));
  cam->SetFocalPoint(c, c, c);
  cam->SetPosition(c + 35, c - 45, c + 25);
  ren->ResetCameraClippingRange();
  // Auto (the default) culls with llvmpipe, the renderer of these tests.
  mapper->SetOcclusionCulling(vtkParaVizSphereMapper::CullingAuto);
  Capture(win);
  const std::string renderer = win->ReportCapabilities();
  const bool software = renderer.find("llvmpipe") != std::string::npos;
  Check(mapper->GetLastRenderCulled() == software,
        std::string("Auto culls exactly with a software rasterizer (") +
          (software ? "llvmpipe" : "not llvmpipe") + ")");
  mapper->OcclusionCullingOn();
  // Translucent spheres: no culling.
  actor->GetProperty()->SetOpacity(0.5);
  Capture(win);
  Check(mapper->GetNumberOfDrawnSpheres() == mapper->GetNumberOfSpheres() &&
          !mapper->GetLastRenderCulled(),
        "translucent spheres are all drawn (no culling)");
  actor->GetProperty()->SetOpacity(1);
  // Specular 0 leaves its terms out of the shader; on and off again rebuild it.
  const std::vector<unsigned char> dull = Capture(win);
  actor->GetProperty()->SetSpecular(0.6);
  actor->GetProperty()->SetSpecularPower(20);
  const std::vector<unsigned char> shiny = Capture(win);
  actor->GetProperty()->SetSpecular(0);
  const std::vector<unsigned char> dullAgain = Capture(win);
  Check(Differing(dull, shiny) > 100, "specular on changes the image (shader rebuilt)");
  Check(Differing(dull, dullAgain) == 0, "specular off again gives the first image back");
  std::printf("sphere culling test: %s\n", Failures ? "FAILED" : "passed");
  return Failures ? 1 : 0;
}
