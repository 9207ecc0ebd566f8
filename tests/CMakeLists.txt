find_package(Catch2 REQUIRED)
include(CTest)
include(Catch)

add_library(tachopll_test_main OBJECT catch_main.cpp)
target_link_libraries(tachopll_test_main PUBLIC Catch2::Catch2)

# One Catch2 executable per concept; every TEST_CASE becomes a ctest test with the given label.
function(tachopll_add_test name label)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:tachopll_test_main>)
  target_link_libraries(${name} PRIVATE tachopll_core Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TACHOPLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TACHOPLL_BINARY="$<TARGET_FILE:tachopll>")
  catch_discover_tests(${name} PROPERTIES LABELS ${label})
endfunction()

tachopll_add_test(quantity_test unit units/quantity_test.cpp)
tachopll_add_test(engineering_notation_test unit units/engineering_notation_test.cpp)
tachopll_add_test(spec_json_test unit spec/spec_json_test.cpp)
tachopll_add_test(frequency_window_test unit window/frequency_window_test.cpp)
tachopll_add_test(feasibility_test unit window/feasibility_test.cpp)
tachopll_add_test(vco_law_test unit chips/vco_law_test.cpp)
tachopll_add_test(chip_library_test unit chips/chip_library_test.cpp)
tachopll_add_test(eseries_test unit chips/eseries_test.cpp)
tachopll_add_test(nlopt_minimizer_test unit design/nlopt_minimizer_test.cpp)
tachopll_add_test(cli_test cli cli/cli_test.cpp)
add_dependencies(cli_test tachopll)
