# ParaViz::Rendering: the ParaViz Render View (vtkParaVizRenderView), its synchronizers, the
# render manager for plain VTK MPI programs and the statistics information object.
vtk_module_add_module(ParaViz::Rendering
  CLASSES
    vtkPVParaVizStatisticsInformation
    vtkParaVizRenderManager
    vtkParaVizRenderView
    vtkParaVizSynchronizedRenderer
    vtkParaVizSynchronizedRenderers
  SOURCES vtkParaVizLayout.cxx
  PRIVATE_HEADERS vtkParaVizLayout.h)
