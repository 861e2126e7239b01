# The ParaViz plugin: the server-manager XML of the view, of the sphere representation and of the
# readers/filter, the three VTK
# modules under VTKModule/ (Common, Rendering, IO), and the Python helper package Plugin/paraviz/.
set(_paraviz_modules_dir "${CMAKE_CURRENT_SOURCE_DIR}/../VTKModule")

paraview_add_plugin(ParaViz
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES ParaViz::Common ParaViz::Rendering ParaViz::IO
  MODULE_FILES
    "${_paraviz_modules_dir}/Common/vtk.module"
    "${_paraviz_modules_dir}/Rendering/vtk.module"
    "${_paraviz_modules_dir}/IO/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizViews.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizRepresentations.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizData.xml")

# Ship the Python package next to ParaViz.so: with the plugin directory on PYTHONPATH (or
# sys.path), `import paraviz` works. Copied on every build so edits reach the build tree.
set(_paraviz_py_dest "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ParaViz/paraviz")
add_custom_target(paraviz_python ALL
  COMMAND "${CMAKE_COMMAND}" -E remove_directory "${_paraviz_py_dest}"
  COMMAND "${CMAKE_COMMAND}" -E copy_directory "${CMAKE_CURRENT_SOURCE_DIR}/paraviz" "${_paraviz_py_dest}"
  COMMENT "Copying the paraviz Python package next to ParaViz.so"
  VERBATIM)
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/paraviz"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ParaViz"
  PATTERN "__pycache__" EXCLUDE)
