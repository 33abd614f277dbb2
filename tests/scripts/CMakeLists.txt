# Tests of the scripts' own logic (label "scripts"), run by ctest like the others.
add_test(NAME scripts.soak_criterion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_criterion_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/soak-studio)
set_tests_properties(scripts.soak_criterion PROPERTIES LABELS scripts TIMEOUT 60)
