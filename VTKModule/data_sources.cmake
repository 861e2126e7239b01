# ParaViz data classes (owned by the data engineer), included by VTKModule/CMakeLists.txt and
# added to the ParaViz::ParaVizViews VTK module. Class names without extension; each has a .h and
# a .cxx in this directory. vtkParaVizReaderUtilities.h is a private header shared by the readers
# (only included from their .cxx files).
set(PARAVIZ_DATA_CLASSES
  vtkParaVizPartition)
foreach (_paraviz_data_class IN ITEMS vtkParaVizLAMMPSReader vtkParaVizXYZReader)
  if (EXISTS "${CMAKE_CURRENT_LIST_DIR}/${_paraviz_data_class}.cxx")
    list(APPEND PARAVIZ_DATA_CLASSES ${_paraviz_data_class})
  endif ()
endforeach ()
