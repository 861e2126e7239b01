# ParaViz VTK module: the ParaViz Render View and its synchronizers, the parallel render manager
# for plain VTK programs, the statistics information object, and (from data_sources.cmake, owned
# by the data engineer) the readers and the partition filter.
set(classes
  vtkPVParaVizStatisticsInformation
  vtkParaVizRenderManager
  vtkParaVizRenderView
  vtkParaVizSynchronizedRenderer
  vtkParaVizSynchronizedRenderers)

set(PARAVIZ_DATA_CLASSES)
include("${CMAKE_CURRENT_SOURCE_DIR}/data_sources.cmake" OPTIONAL)
list(APPEND classes ${PARAVIZ_DATA_CLASSES})

vtk_module_add_module(ParaViz::ParaVizViews
  CLASSES ${classes}
  SOURCES vtkParaVizLayout.cxx
  PRIVATE_HEADERS vtkParaVizLayout.h vtkParaVizMetadata.h)

# The algorithm core (static, PIC). Its headers are public here because the decomposition
# metadata header (vtkParaVizMetadata.h) includes Decomposition.h. Never link paraviz_render.
vtk_module_link(ParaViz::ParaVizViews PRIVATE paraviz_core)
vtk_module_include(ParaViz::ParaVizViews PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>")
