# Integration tests: the whole product as a user meets it (install, build against it, run `hanav`).
# They need a complete build (`cmake --install` copies the `hanav` binary and every plugin), which
# ctest runs after; label `integration` (`ctest -L integration`).

# The plugin SDK from a third party's side: install into a temporary prefix, build the term
# template (plugins/templates/term_template) against it, list and validate its plugin.
add_test(NAME sdk_template_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_template_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk_template_test PROPERTIES LABELS integration TIMEOUT 600)
