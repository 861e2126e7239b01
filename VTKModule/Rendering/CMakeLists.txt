# ParaViz::Rendering: the ParaViz Render View (vtkParaVizRenderView), its
# vtkPVSynchronizedRenderer (vtkParaVizSynchronizedRenderer) owning the ParaViz
# vtkSynchronizedRenderers (vtkParaVizImageCompositor), the render manager for plain VTK MPI
# programs, the statistics information object and the "ParaViz Spheres" representation
# (vtkParaVizSphereRepresentation and its ray-cast vtkParaVizSphereMapper), and the Point Gaussian
# mapper override whose bounds include the splats (vtkParaVizPointGaussianMapper). What the core needs from VTK objects is in
# vtkParaVizCoreAdapters (the layout logic itself is the core's, src/Layout.h).
vtk_module_add_module(ParaViz::Rendering
  CLASSES
    vtkPVParaVizStatisticsInformation
    vtkParaVizImageCompositor
    vtkParaVizPointGaussianMapper
    vtkParaVizRenderManager
    vtkParaVizRenderView
    vtkParaVizSphereMapper
    vtkParaVizSphereRepresentation
    vtkParaVizSynchronizedRenderer
  SOURCES vtkParaVizCoreAdapters.cxx vtkParaVizImageCompositorPaste.cxx
    vtkParaVizSphereImpostorMapper.cxx
  PRIVATE_HEADERS vtkParaVizCoreAdapters.h vtkParaVizImageCompositorInternals.h
    vtkParaVizSphereImpostorMapper.h)
