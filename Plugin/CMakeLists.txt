# The ParaViz plugin: the view XML (and the data engineer's reader/filter XML when present), the
# VTK module from VTKModule/, and the Python helper package Plugin/paraviz/.
set(_paraviz_xml "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizViews.xml")
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizData.xml")
  list(APPEND _paraviz_xml "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizData.xml")
endif ()

paraview_add_plugin(ParaViz
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES ParaViz::ParaVizViews
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../VTKModule/vtk.module"
  SERVER_MANAGER_XML ${_paraviz_xml})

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
