# The ParaViz plugin: the server-manager XML of the view, of the sphere representation and of the
# readers/filter, the three VTK
# modules under VTKModule/ (Common, Rendering, IO), and the Python helper package Plugin/paraviz/.
set(_paraviz_modules_dir "${CMAKE_CURRENT_SOURCE_DIR}/../VTKModule")

# "ParaViz Spheres" wherever ParaView offers Point Gaussian: one Extension per representation,
# all from one template.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizSpheresExtension.xml.in" _paraviz_extension)
set(_paraviz_extensions "<ServerManagerConfiguration>\n  <ProxyGroup name=\"representations\">\n")
foreach (PARAVIZ_EXTENDED IN ITEMS GeometryRepresentation UnstructuredGridRepresentation
                                   StructuredGridRepresentation UniformGridRepresentation)
  string(CONFIGURE "${_paraviz_extension}" _paraviz_one @ONLY)
  string(APPEND _paraviz_extensions "${_paraviz_one}")
endforeach ()
string(APPEND _paraviz_extensions "  </ProxyGroup>\n</ServerManagerConfiguration>\n")
set(_paraviz_extensions_xml "${CMAKE_CURRENT_BINARY_DIR}/ParaVizSpheresExtensions.xml")
file(WRITE "${_paraviz_extensions_xml}.tmp" "${_paraviz_extensions}")
configure_file("${_paraviz_extensions_xml}.tmp" "${_paraviz_extensions_xml}" COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/ParaVizSpheresExtension.xml.in")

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
    "${_paraviz_extensions_xml}"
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
