# ptrender's command line: exit status and the one stderr line of every
# failure, the built-in scene's PNG, --raw .npy and --frames JSON, scene files
# and readers. Each test is one case of TestPTRender.py (run with the system
# Python, which sees ParaView's vtkmodules and numpy, and the build's package
# projectedtetra, which reads the PNGs); the bad files a case
# needs are written into its own folder under PT_TEST_OUTPUT_DIR at test
# time. Cases on ../shared/data skip (status 125) when the file is absent.
set(pt_cli_driver "${CMAKE_CURRENT_SOURCE_DIR}/TestPTRender.py")
set(pt_cli_output "${PT_TEST_OUTPUT_DIR}/CommandLine")

# Failures: exit status 2 and exactly one line on stderr.
set(pt_cli_error_cases
  help
  unknown_option
  missing_option_value
  missing_input
  unknown_extension
  polydata_input
  malformed_vtu
  malformed_vtk
  bad_exodus
  unknown_scalar
  bad_component
  tf_missing_file
  tf_syntax
  tf_not_object
  tf_color_shape
  tf_opacity_unsorted
  tf_value_range
  tf_missing_unit_distance
  tf_unit_distance_type
  tf_bad_opacity_model
  camera_syntax
  camera_position_type
  camera_missing_view_up
  camera_view_angle_range
  camera_view_up_parallel
  camera_clipping_range
  unknown_method
  unknown_sort
  bad_size_zero
  bad_size_text
  bad_size_missing
  bad_integration
  bad_opacity_model
  bad_frames
  bad_interactive
  bad_grid_bars
  output_directory_missing)
# Rendering: need the filters and the mapper.
set(pt_cli_render_cases
  no_3d_cells
  default_scene
  frames
  interactive_frames
  save_and_reload_scene
  scene_files
  opacity_model_option
  method_names
  background_grid
  grid_bars
  cell_scalars
  tiny_mesh
  legacy_cells_overflow
  declared_sizes
  polyhedra
  legacy_field_errors
  referenced_files
  progress_bar
  gl_out_of_memory)
# Readers on ../shared/data.
set(pt_cli_data_cases
  data_legacy_tetra
  data_legacy_hexahedra
  data_structured_grid
  data_image_legacy
  data_image_xml
  data_exodus
  data_vtu_cell_array
  data_quadratic_cell_only)

foreach (case IN LISTS pt_cli_error_cases pt_cli_render_cases pt_cli_data_cases)
  add_test(NAME CommandLine_${case}
    COMMAND "${Python3_EXECUTABLE}" "${pt_cli_driver}"
      --ptrender "$<TARGET_FILE:ptrender>"
      --output-dir "${pt_cli_output}"
      --data-dir "${PT_DATA_DIR}"
      ${case})
  set_tests_properties(CommandLine_${case} PROPERTIES
    ENVIRONMENT "${PT_PYTHON_TEST_ENV}"
    SKIP_RETURN_CODE 125
    LABELS "cli"
    TIMEOUT 300)
endforeach ()
