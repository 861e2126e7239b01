// ParaViz: vtkParaVizRenderManager in a plain VTK MPI program (no ParaView), and its test.
//
//   mpirun -np N TestParaVizRenderManager [ParaViz|ZBuffer] [out.png]
//
// Every rank builds only its own box of spheres (box = rank of the core's FactorGrid(N) grid
// over [0,1]^3, atoms kept one radius away from the box faces), renders it, and the render
// manager composites on rank 0. Rank 0 then renders all boxes alone in a second window with the
// same camera (the serial reference) and compares: at most 0.5% of the pixels may differ by more
// than 24/255 in a channel (ties between equally deep fragments). It also requires that the
// compositor really exchanged messages when N > 1. Needs an X display (GLX).
#include "vtkParaVizRenderManager.h"

#include "Compositor.h"
#include "Decomposition.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkMPIController.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
constexpr double Radius = 0.03;
constexpr int AtomsPerBox = 60;
constexpr int Width = 240;
constexpr int Height = 200;

vtkSmartPointer<vtkActor> MakeBoxActor(const paraviz::Decomposition& d, int box)
{
  const auto b = d.GetBoxBounds(box);
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(1000 + box);
  vtkNew<vtkPoints> points;
  for (int i = 0; i < AtomsPerBox; ++i)
  {
    double p[3];
    for (int a = 0; a < 3; ++a)
    {
      rng->Next();
      p[a] = b[2 * a] + Radius + (b[2 * a + 1] - b[2 * a] - 2 * Radius) * rng->GetValue();
    }
    points->InsertNextPoint(p);
  }
  vtkNew<vtkPolyData> atoms;
  atoms->SetPoints(points);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(Radius);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(atoms);
  mapper->SetSourceConnection(sphere->GetOutputPort());
  mapper->ScalingOff();
  mapper->OrientOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const double hue = (box % 7) / 7.0;
  actor->GetProperty()->SetColor(0.3 + 0.7 * hue, 0.9 - 0.6 * hue,
                                 0.4 + 0.5 * std::fabs(0.5 - hue));
  return actor;
}

void SetCamera(vtkCamera* camera)
{
  camera->SetPosition(2.2, 1.7, 2.6);
  camera->SetFocalPoint(0.5, 0.5, 0.5);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();
  const std::string modeName = argc > 1 ? argv[1] : "ParaViz";
  const char* out = argc > 2 ? argv[2] : nullptr;
  int status = 0;
  {
    paraviz::Decomposition d;
    d.SetUniform(paraviz::FactorGrid(ranks), { { 0, 1, 0, 1, 0, 1 } });
    vtkSmartPointer<vtkActor> mine = MakeBoxActor(d, rank);

    vtkNew<vtkRenderWindow> window;
    window->SetSize(Width, Height);
    window->SetAlphaBitPlanes(1); // alpha 0 marks empty pixels for the compositor
    window->SetMultiSamples(0);
    window->OffScreenRenderingOn();
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.15, 0.15, 0.2);
    renderer->AddActor(mine);
    window->AddRenderer(renderer);

    vtkNew<vtkParaVizRenderManager> manager;
    manager->SetRenderWindow(window);
    manager->SetController(controller);
    paraviz::CompositeMode mode = paraviz::CompositeMode::ParaViz;
    if (!paraviz::ParseCompositeMode(modeName, mode))
    {
      std::printf("unknown compositor %s\n", modeName.c_str());
      status = 1; // composites with ParaViz; the statistics check below fails
    }
    manager->SetCompositeMode(mode);
    // Collective: where the boxes are (inferred from the ranks' bounds of their data).
    mine->GetMapper()->Update();
    double bounds[6];
    mine->GetMapper()->GetInputAsDataSet()->GetBounds(bounds);
    const int partitioned = manager->SetDecompositionFromLocalBounds(bounds);
    manager->InitializePieces();
    if (rank == 0)
    {
      std::printf("ranks=%d mode=%s partition=%s\n", ranks, modeName.c_str(),
                  manager->GetPartitionStatus());
      if (!partitioned)
      {
        status = 1;
      }
      SetCamera(renderer->GetActiveCamera());
      manager->ResetAllCameras();
      SetCamera(renderer->GetActiveCamera());
      window->Render(); // renders on every rank, composites onto rank 0
      vtkNew<vtkUnsignedCharArray> composited;
      manager->GetPixelData(composited);
      const std::string stats = manager->GetLastFrameStatistics();
      std::printf("stats: %s\n", stats.c_str());
      manager->StopServices();

      // The serial reference: every box in one renderer, same camera.
      vtkNew<vtkRenderWindow> refWindow;
      refWindow->SetSize(Width, Height);
      refWindow->SetMultiSamples(0);
      refWindow->OffScreenRenderingOn();
      vtkNew<vtkRenderer> refRenderer;
      refRenderer->SetBackground(0.15, 0.15, 0.2);
      for (int b = 0; b < ranks; ++b)
      {
        refRenderer->AddActor(MakeBoxActor(d, b));
      }
      refRenderer->GetActiveCamera()->DeepCopy(renderer->GetActiveCamera());
      refWindow->AddRenderer(refRenderer);
      refWindow->Render();
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(refWindow);
      grab->SetInputBufferTypeToRGB();
      grab->ReadFrontBufferOff();
      grab->ShouldRerenderOff();
      grab->Update();
      vtkUnsignedCharArray* ref =
        vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());

      const int nc = composited->GetNumberOfComponents();
      const vtkIdType n = static_cast<vtkIdType>(Width) * Height;
      vtkIdType differ = 0, foreground = 0;
      if (!ref || composited->GetNumberOfTuples() != n || ref->GetNumberOfTuples() != n)
      {
        std::printf("image sizes differ: composited %lld, reference %lld\n",
                    static_cast<long long>(composited->GetNumberOfTuples()),
                    static_cast<long long>(ref ? ref->GetNumberOfTuples() : -1));
        status = 1;
      }
      else
      {
        const unsigned char bg[3] = { 38, 38, 51 };
        for (vtkIdType i = 0; i < n; ++i)
        {
          int worst = 0, fromBg = 0;
          for (int c = 0; c < 3; ++c)
          {
            const int a = composited->GetValue(i * nc + c);
            const int b = ref->GetValue(i * 3 + c);
            worst = std::max(worst, std::abs(a - b));
            fromBg = std::max(fromBg, std::abs(b - bg[c]));
          }
          differ += worst > 24 ? 1 : 0;
          foreground += fromBg > 8 ? 1 : 0;
        }
        const double fraction = static_cast<double>(differ) / n;
        std::printf("differing=%.5f foreground_px=%lld\n", fraction,
                    static_cast<long long>(foreground));
        if (fraction > 0.005 || foreground < 500)
        {
          status = 1;
        }
      }
      if (ranks > 1 && stats.find("messages=0 ") != std::string::npos)
      {
        std::printf("no messages: nothing was composited\n");
        status = 1;
      }
      if (stats.find("compositor=" + modeName) == std::string::npos)
      {
        std::printf("wrong compositor in the statistics\n");
        status = 1;
      }
      if (out)
      {
        vtkNew<vtkImageData> image;
        image->SetDimensions(Width, Height, 1);
        image->GetPointData()->SetScalars(composited);
        vtkNew<vtkPNGWriter> writer;
        writer->SetFileName(out);
        writer->SetInputData(image);
        writer->Write();
      }
      std::printf("%s\n", status ? "FAILED" : "OK");
    }
    else
    {
      manager->StartServices(); // until rank 0 calls StopServices()
    }
    controller->Broadcast(&status, 1, 0);
  }
  controller->Finalize();
  return status;
}
