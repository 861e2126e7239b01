# ParaViz::IO: the particle readers (vtkParaVizAtomReader and its LAMMPS and XYZ formats) and the
# partition filter. The readers' text handling is the VTK-free paraviz_atomtext (src/io).
vtk_module_add_module(ParaViz::IO
  CLASSES
    vtkParaVizAtomReader
    vtkParaVizLAMMPSReader
    vtkParaVizPartition
    vtkParaVizXYZReader
  SOURCES vtkParaVizAtomIndex.cxx vtkParaVizPointExchange.cxx
  PRIVATE_HEADERS vtkParaVizAtomFormat.h vtkParaVizAtomIndex.h vtkParaVizPointExchange.h)
vtk_module_link(ParaViz::IO PRIVATE paraviz_atomtext)
