# The layers of src/ only look down (issue 12), tests/architecture/check_layers.py:
#
# architecture.layers            every #include "..." in src/ against the script's table of rules;
#                                a violation fails, named as file:line and the include.
# architecture.layers_self_test  the checker on fake trees: one planted violation per rule must be
#                                found (and reported by file:line), a clean tree must pass.
#
# Standard library only; run by /usr/bin/python3 like the other script tests.
add_test(NAME architecture.layers
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/architecture/check_layers.py --src ${PROJECT_SOURCE_DIR}/src)
add_test(NAME architecture.layers_self_test
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/architecture/check_layers.py --self-test)
set_tests_properties(architecture.layers architecture.layers_self_test PROPERTIES TIMEOUT 60 LABELS architecture)
