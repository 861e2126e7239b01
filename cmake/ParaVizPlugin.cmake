# ParaViz ParaView plugin: the three VTK modules under VTKModule/ (Common, Rendering, IO)
# wrapped into the plugin library `ParaViz` (ParaViz.so).
#
# Included by the top-level CMakeLists.txt after src/ (it needs the `paraviz_core` target).
# The plugin lands in <build>/lib/paraview-5.11/plugins/ParaViz/ParaViz.so, next to the Python
# helper package (<build>/lib/paraview-5.11/plugins/ParaViz/paraviz/).

get_filename_component(_paraviz_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

paraview_plugin_scan(
  PLUGIN_FILES      "${_paraviz_root}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  _paraviz_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# ParaView loads plugins as shared libraries; keep the rest of the project's default.
set(_paraviz_saved_shared "${BUILD_SHARED_LIBS}")
set(BUILD_SHARED_LIBS ON)

paraview_plugin_build(
  RUNTIME_DESTINATION   "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY  "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME     "paraviz.plugins.xml"
  # The XML documentation generator needs Qt5 development files, which the build does not need.
  DISABLE_XML_DOCUMENTATION ON
  TARGET                ParaViz_plugins
  PLUGINS               ${_paraviz_plugins})

set(BUILD_SHARED_LIBS "${_paraviz_saved_shared}")

# Where the plugin and its Python package are, for tests and scripts.
set(PARAVIZ_PLUGIN_DIR
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ParaViz"
  CACHE INTERNAL "Directory holding ParaViz.so and the paraviz Python package")
set(PARAVIZ_PLUGIN_LIBRARY "${PARAVIZ_PLUGIN_DIR}/ParaViz.so"
  CACHE INTERNAL "Path of the ParaViz plugin library")
