# Tests of the scripts' own logic (label "scripts"), run by ctest like the others.
add_test(NAME scripts.soak_criterion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_criterion_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/soak-studio)
set_tests_properties(scripts.soak_criterion PROPERTIES LABELS scripts TIMEOUT 60)

# Every tracked C++ source is formatted with the root .clang-format (the brief's style rule).
add_test(NAME scripts.format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(scripts.format PROPERTIES LABELS scripts TIMEOUT 120)

# Real-data tests skip without the logs and fail under PARKMAP_REQUIRE_DATA=1 (issue 22); in
# the tree that builds the core tests (scripts/test: the ASan tree).
if(TARGET parkmap_core_tests)
  add_test(NAME scripts.real_data_rule
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_data_rule_test.sh
                   $<TARGET_FILE:parkmap_core_tests>)
  set_tests_properties(scripts.real_data_rule PROPERTIES LABELS scripts TIMEOUT 300)
endif()
