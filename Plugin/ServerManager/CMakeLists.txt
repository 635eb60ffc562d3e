# Two small classes that let XML/ProjectedTetrahedra.xml add a volume mapper
# to ParaView's Volume representation without replacing any of its proxies:
#  - vtkPTVolumeModeRegistrar (render and data servers) hands the mapper to
#    vtkUnstructuredGridVolumeRepresentation::AddVolumeMapper;
#  - vtkSMPTVolumeModeDomain (client) appends the mode's name to the
#    representation's "SelectMapper" list, so the panel and Python offer it,
#    and points the registrar at the mapper and the representation.
# No class of the plugin is created on a process that does not need it, so
# a client without the plugin gets error messages, not ParaView's abort on a
# VTK class it cannot create (README, "ParaView client-server").
vtk_module_add_module(PT::ServerManager
  CLASSES
    vtkPTVolumeModeRegistrar
    vtkSMPTVolumeModeDomain)
