# scripts/doc_figures.py on a fixture of rtl_gen reports and a doc with the
# tables written out by hand (doc_figures/).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME doc_figures_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_figures_test.py -v)
set_tests_properties(doc_figures_test PROPERTIES LABELS unit TIMEOUT 60)
add_subdirectory(handoff)
