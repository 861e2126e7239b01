# paraviz-lammps: a running LAMMPS rendered in situ through ParaView Catalyst (legacy API) on the
# simulation's own decomposition. Needs Debian's liblammps-dev; without it the driver is not
# built (a message says so) and the in situ tests are not registered.
find_package(LAMMPS QUIET)
find_library(PARAVIZ_CATALYST_LIBRARY NAMES vtkPVCatalyst-pv5.11)
find_library(PARAVIZ_PYTHON_CATALYST_LIBRARY NAMES vtkPVPythonCatalyst-pv5.11)
find_library(PARAVIZ_REMOTING_APPLICATION_LIBRARY NAMES vtkRemotingApplication-pv5.11)
if (NOT TARGET LAMMPS::lammps OR NOT PARAVIZ_CATALYST_LIBRARY OR
    NOT PARAVIZ_PYTHON_CATALYST_LIBRARY OR NOT PARAVIZ_REMOTING_APPLICATION_LIBRARY)
  message(STATUS "ParaViz in situ: liblammps-dev or ParaView's Catalyst libraries not found; "
    "paraviz-lammps is not built")
  set(PARAVIZ_HAVE_INSITU OFF PARENT_SCOPE)
  return ()
endif ()
set(PARAVIZ_HAVE_INSITU ON PARENT_SCOPE)

# find_package(ParaView COMPONENTS Catalyst) fails at generate time in Debian's build (missing
# dependency targets, and so does linking ParaView::RemotingApplication), so the two Catalyst
# libraries and RemotingApplication (vtkInitializationHelper) are linked directly; their headers are in
# ParaView's include directory, which the ParaView targets bring.
add_executable(paraviz-lammps paraviz-lammps.cxx LAMMPSAdaptor.cxx LAMMPSAdaptor.h)
target_link_libraries(paraviz-lammps PRIVATE
  paraviz_insitu_options paraviz_core ParaViz::IO ParaViz::Common
  LAMMPS::lammps
  "${PARAVIZ_PYTHON_CATALYST_LIBRARY}" "${PARAVIZ_CATALYST_LIBRARY}"
  "${PARAVIZ_REMOTING_APPLICATION_LIBRARY}"
  ParaView::RemotingServerManager ParaView::RemotingCore
  ParaView::RemotingViews
  VTK::ParallelMPI VTK::CommonDataModel)
target_compile_definitions(paraviz-lammps PRIVATE LAMMPS_LIB_MPI
  "PARAVIZ_PLUGIN_FILE=\"${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ParaViz/ParaViz.so\"")
target_compile_options(paraviz-lammps PRIVATE -Wall -Wextra)
add_dependencies(paraviz-lammps ParaViz paraviz_python)
