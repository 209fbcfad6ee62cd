# The documentation's promises against the files and the program (check_docs.py): README.md under
# 200 lines with the two commands and a link to every page of docs/, and every subcommand and
# option that `propopt ... --help` lists named in docs/cli.md. A plain Python script, so it needs
# only an interpreter (Debian's /usr/bin/python3 where it is there).
find_program(PROPOPT_DOCS_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT PROPOPT_DOCS_PYTHON)
  find_program(PROPOPT_DOCS_PYTHON NAMES python3)
endif()
if(PROPOPT_DOCS_PYTHON)
  add_test(NAME docs.readme_and_cli_reference
    COMMAND ${PROPOPT_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:propopt>)
  set_tests_properties(docs.readme_and_cli_reference PROPERTIES LABELS unit TIMEOUT 120)
else()
  message(STATUS "python3 not found: the documentation check (tests/docs) is not registered")
endif()
