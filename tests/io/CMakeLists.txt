# The file formats: case readers, all-or-nothing output folders, figures, CONMIN problem files
# (links only the io libraries and conmin_lab, the default case of the coupling tests and the reference readers of tests/support).
propopt_add_test(io_tests LABELS unit
  SOURCES case_test.cpp bem_case_reader_test.cpp plot_test.cpp plot_quoting_test.cpp plot_batch_test.cpp atomic_output_test.cpp
          case_keys_test.cpp conmin_problem_test.cpp checked_json_test.cpp strict_json_test.cpp progress_test.cpp output_text_test.cpp
          plot_full_disk_test.cpp section_drag_shape_test.cpp optimize_settings_edit_test.cpp terminal_text_test.cpp
          number_text_test.cpp
  LIBS propopt_case_formats propopt_plot conmin_lab coupling_test_support legacy_reference cli_runner)
add_dependencies(io_tests propopt)
