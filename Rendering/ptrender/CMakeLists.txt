# ptrender: the command-line renderer (see `ptrender --help`).
# ptrender.cxx holds main and Run, which calls the stages; each stage has its
# own .h/.cxx pair (the comment at the top of ptrender.cxx says which).
add_executable(ptrender
  ptrender.cxx
  ptDeclaredSizes.cxx
  ptDeclaredSizes.h
  ptDiagnostics.cxx
  ptDiagnostics.h
  ptHelp.cxx
  ptHelp.h
  ptImageOutput.cxx
  ptImageOutput.h
  ptInput.cxx
  ptInput.h
  ptMapperMethod.cxx
  ptMapperMethod.h
  ptMesh.cxx
  ptMesh.h
  ptMethod.cxx
  ptMethod.h
  ptOptions.cxx
  ptOptions.h
  ptProgressBar.cxx
  ptProgressBar.h
  ptReferenceMethod.cxx
  ptReferenceMethod.h
  ptScene.cxx
  ptScene.h
  ptTiming.cxx
  ptTiming.h
  ptView.cxx
  ptView.h)
target_link_libraries(ptrender PRIVATE PT::Rendering PT::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOImage VTK::IOLegacy VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
  VTK::cli11 VTK::nlohmannjson VTK::vtksys)
vtk_module_autoinit(TARGETS ptrender MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)

# Exodus II through vtkExodusIIReader. Linking the VTK::IOExodus target would
# pull in VTK::exodusII -> VTK::netcdf / VTK::hdf5, whose link interfaces name
# NetCDF::NetCDF and hdf5::hdf5: those exist only with the NetCDF/HDF5
# development packages, which ParaView's runtime does not need. The reader's
# library (which carries its own dependencies) and its header (in ParaView's
# include directory, already used) are all ptrender needs, so link the file.
if (TARGET VTK::IOExodus)
  target_link_libraries(ptrender PRIVATE "$<TARGET_FILE:VTK::IOExodus>")
  target_compile_definitions(ptrender PRIVATE PTRENDER_HAVE_EXODUS)
endif ()

# Installed to <prefix>/bin, finding the project's libraries in <prefix>/lib.
set_target_properties(ptrender PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ptrender RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
