# ParaViz::IO: the particle readers and the partition filter.
vtk_module_add_module(ParaViz::IO
  CLASSES
    vtkParaVizLAMMPSReader
    vtkParaVizPartition
    vtkParaVizXYZReader
  PRIVATE_HEADERS vtkParaVizReaderUtilities.h)
