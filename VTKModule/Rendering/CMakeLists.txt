# ParaViz::Rendering: the ParaViz Render View (vtkParaVizRenderView), its
# vtkPVSynchronizedRenderer (vtkParaVizSynchronizedRenderer) owning the ParaViz
# vtkSynchronizedRenderers (vtkParaVizImageCompositor), the render manager for plain VTK MPI
# programs and the statistics information object. What the core needs from VTK objects is in
# vtkParaVizCoreAdapters (the layout logic itself is the core's, src/Layout.h).
vtk_module_add_module(ParaViz::Rendering
  CLASSES
    vtkPVParaVizStatisticsInformation
    vtkParaVizImageCompositor
    vtkParaVizRenderManager
    vtkParaVizRenderView
    vtkParaVizSynchronizedRenderer
  SOURCES vtkParaVizCoreAdapters.cxx
  PRIVATE_HEADERS vtkParaVizCoreAdapters.h)
