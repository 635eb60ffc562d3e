# The ParaView plugin: client-server wrapping of PT::Filters and
# PT::Rendering, the server-manager XML (XML/ProjectedTetrahedra.xml), and
# PT::ServerManager (ServerManager/), the two helper classes that XML needs
# to add vtkPTVolumeMapper to the Volume representation's mode list.
#
# PT::ServerManager is built here rather than through paraview_add_plugin's
# MODULE_FILES: that would build it under the package name
# "ProjectedTetrahedra", which the top level already uses for its modules.
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/ServerManager/vtk.module"
  REQUEST_MODULES  PT::ServerManager
  PROVIDES_MODULES pt_sm_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES               ${pt_sm_modules}
  PACKAGE               ProjectedTetrahedraServerManager
  INSTALL_EXPORT        ProjectedTetrahedraServerManager
  ARCHIVE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/projectedtetra"
  CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/projectedtetra"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/ProjectedTetrahedra"
  ENABLE_WRAPPING       ON)

# REQUIRED_ON_SERVER and REQUIRED_ON_CLIENT: the plugin must be loaded on
# both sides of a client-server session (the client needs the domain that
# lists the mode, the servers the mapper). ParaView 5.11 acts on them in the
# GUI only: on connecting, and in Tools > Manage Plugins, it checks both
# sides (vtkSMPluginManager::FulfillPluginRequirements), loads the server's
# copy itself when the server knows the plugin but has not loaded it, and
# otherwise opens the plugin dialog, which says "Must be loaded on server as
# well". pvpython's LoadPlugin checks nothing (README, "ParaView
# client-server"; Testing/ParaView/ParaViewPTClientServer.py).
#
# Help pages (XML_DOCUMENTATION, where the toolchain allows): ParaView turns
# the XML's <Documentation> elements into HTML pages, one per proxy, with
# Qt's xmlpatterns, adds the page of Documentation/ (DOCUMENTATION_DIR: an
# overview, index.html), compiles them with qhelpgenerator
# (Qt5::qhelpgenerator, from Qt5Help's CMake package) into a .qch, and embeds
# that in the plugin; the GUI registers it on loading the plugin (Help >
# ParaView Help, and the panel's "?" button on our source and filter). On
# Debian 12 xmlpatterns is qtxmlpatterns5-dev-tools (/usr/bin/xmlpatterns is
# only qtchooser's name for it) and Qt5Help's CMake package is qttools5-dev,
# both in .ci/setup-debian. Without them the plugin is built without help
# pages (said once at configure); the <Documentation> still gives the
# panel's tooltips and Python's help().
find_program(PT_XMLPATTERNS_EXECUTABLE NAMES xmlpatterns-qt5 xmlpatterns
  HINTS /usr/lib/qt5/bin
  DOC "Qt's xmlpatterns, for the plugin's help pages")
set(pt_help_works OFF)
if (PT_XMLPATTERNS_EXECUTABLE)
  # qtchooser's /usr/bin/xmlpatterns exists without the tool behind it.
  execute_process(COMMAND "${PT_XMLPATTERNS_EXECUTABLE}" -help
    RESULT_VARIABLE pt_xmlpatterns_result OUTPUT_QUIET ERROR_QUIET)
  find_package(Qt5 QUIET COMPONENTS Help)
  if (pt_xmlpatterns_result EQUAL 0 AND TARGET Qt5::qhelpgenerator)
    set(pt_help_works ON)
  endif ()
endif ()
option(PT_PLUGIN_HELP "Build the ParaView plugin's help pages (needs xmlpatterns and Qt5Help)"
  ${pt_help_works})
if (PT_PLUGIN_HELP AND NOT pt_help_works)
  message(FATAL_ERROR "PT_PLUGIN_HELP is ON but Qt's xmlpatterns (qtxmlpatterns5-dev-tools) or "
    "Qt5Help's CMake package (qttools5-dev) is missing.")
elseif (NOT PT_PLUGIN_HELP)
  message(STATUS "ParaView plugin: no help pages (Qt's xmlpatterns or Qt5Help not found: "
    "qtxmlpatterns5-dev-tools, qttools5-dev); tooltips and help() still have the documentation")
endif ()
set(pt_help_args XML_DOCUMENTATION OFF)
if (PT_PLUGIN_HELP)
  # The table of contents is ParaView's default: Documentation/index.html
  # first, then every page by its title.
  set(pt_help_args
    XML_DOCUMENTATION ON
    DOCUMENTATION_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Documentation")
endif ()
paraview_add_plugin(ProjectedTetrahedra
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION            "${PROJECT_VERSION}"
  MODULES            PT::Filters PT::Rendering PT::ServerManager
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/XML/ProjectedTetrahedra.xml"
  ${pt_help_args})
if (PT_PLUGIN_HELP)
  # ParaView 5.11's help rules miss two dependencies: the pages (and their
  # .xslt stamp) on the XML they are made from, and the .qch on the pages
  # (an order dependency only). Without these an edited XML leaves stale
  # help in the plugin until a clean build.
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ProjectedTetrahedra_doc.xslt"
    DEPENDS "${PROJECT_SOURCE_DIR}/XML/ProjectedTetrahedra.xml"
    APPEND)
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ProjectedTetrahedra.qch"
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ProjectedTetrahedra_doc.xslt"
    APPEND)
endif ()
