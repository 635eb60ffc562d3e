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
# XML_DOCUMENTATION stays OFF: it needs Qt's xmlpatterns, which Debian 12's
# qtchooser names but no installed package provides (qtxmlpatterns5-dev-tools
# is not in .ci/setup-debian); the XML's <Documentation> is what the panel's
# tooltips and Python's help() show.
paraview_add_plugin(ProjectedTetrahedra
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION            "${PROJECT_VERSION}"
  MODULES            PT::Filters PT::Rendering PT::ServerManager
  SERVER_MANAGER_XML "${PROJECT_SOURCE_DIR}/XML/ProjectedTetrahedra.xml"
  XML_DOCUMENTATION  OFF)
