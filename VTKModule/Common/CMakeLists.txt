# ParaViz::Common: the decomposition metadata that the readers and the partition filter attach
# and the view reads (vtkParaVizMetadata.h, header-only), the one controller -> MPI
# communicator helper (vtkParaVizMPIUtilities), huge-page advice for the VTK arrays a read
# fills (vtkParaVizHugePages.h, header-only) and the arrays whose ranges take one pass
# (vtkParaVizRangeArrays).
vtk_module_add_module(ParaViz::Common
  SOURCES vtkParaVizMPIUtilities.cxx vtkParaVizRangeArrays.cxx
  HEADERS vtkParaVizHugePages.h vtkParaVizMetadata.h vtkParaVizMPIUtilities.h
    vtkParaVizRangeArrays.h)

# The algorithm core (static, PIC). Its headers are public: vtkParaVizMetadata.h includes
# Decomposition.h. Never link paraviz_render into a module.
vtk_module_link(ParaViz::Common PUBLIC paraviz_core)
vtk_module_include(ParaViz::Common PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>")
