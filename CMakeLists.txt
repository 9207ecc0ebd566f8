cmake_minimum_required(VERSION 3.20)
project(tachopll VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TACHOPLL_WERROR "Treat compiler warnings as errors" OFF)
option(TACHOPLL_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(TACHOPLL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TACHOPLL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(NLopt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(TACHOPLL_WERROR)
  add_compile_options(-Werror)
endif()
if(TACHOPLL_SANITIZE)
  # Any report aborts the test that triggered it, so CI fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The chip models are data: datasheets/*.json, compiled into the library.
set(TACHOPLL_DATASHEETS
    ${CMAKE_SOURCE_DIR}/datasheets/cd4046b.json
    ${CMAKE_SOURCE_DIR}/datasheets/74hc4046a.json
    ${CMAKE_SOURCE_DIR}/datasheets/passives.json
    ${CMAKE_SOURCE_DIR}/datasheets/logic.json
    ${CMAKE_SOURCE_DIR}/datasheets/opamps.json
    ${CMAKE_SOURCE_DIR}/datasheets/kicad_symbols.json)
set(TACHOPLL_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_datasheets.cpp)
string(REPLACE ";" "|" TACHOPLL_DATASHEETS_ARG "${TACHOPLL_DATASHEETS}")
add_custom_command(
  OUTPUT ${TACHOPLL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DINPUTS=${TACHOPLL_DATASHEETS_ARG} -DOUTPUT=${TACHOPLL_EMBEDDED}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_datasheets.cmake
  DEPENDS ${TACHOPLL_DATASHEETS} ${CMAKE_SOURCE_DIR}/cmake/embed_datasheets.cmake
  COMMENT "Embedding datasheets/*.json"
  VERBATIM)

add_library(tachopll_core STATIC
  src/units/engineering_notation.cpp
  src/spec/vocabulary.cpp
  src/spec/finding.cpp
  src/spec/input_error.cpp
  src/spec/json_reader.cpp
  src/spec/json_structure.cpp
  src/spec/spec_json.cpp
  src/window/frequency_window.cpp
  src/window/feasibility.cpp
  src/chips/table_1d.cpp
  src/chips/vco_law.cpp
  src/chips/chip_model.cpp
  src/chips/embedded_datasheets.cpp
  src/chips/chip_library.cpp
  src/chips/passive_library.cpp
  src/chips/ic_catalog.cpp
  src/chips/kicad_symbol_library.cpp
  src/chips/chip_checks.cpp
  src/chips/eseries.cpp
  src/sim/profile.cpp
  src/sim/motor_response.cpp
  src/sim/encoder.cpp
  src/sim/heap_tuning.cpp
  src/sim/pll_circuit.cpp
  src/sim/loop_filter.cpp
  src/sim/loop_settling.cpp
  src/sim/pll_simulator.cpp
  src/sim/averaged_pll_simulator.cpp
  src/sim/small_signal_pll_model.cpp
  src/sim/standstill_detector.cpp
  src/sim/direction_detector.cpp
  src/sim/run_size.cpp
  src/sim/experiment.cpp
  src/sim/estimators/estimators.cpp
  src/sim/metrics.cpp
  src/sim/scenario.cpp
  src/design/spec_check.cpp
  src/design/circuit_design.cpp
  src/design/calibration.cpp
  src/design/topology.cpp
  src/design/hand_design.cpp
  src/design/front_end.cpp
  src/design/design_file.cpp
  src/design/loop_analysis.cpp
  src/design/evaluator.cpp
  src/design/requirements.cpp
  src/design/variation.cpp
  src/design/method_choice.cpp
  src/design/monte_carlo.cpp
  src/design/linearised_build_model.cpp
  src/design/sig_front_end.cpp
  src/design/opamp_choice.cpp
  src/design/sensor_interface.cpp
  src/design/standstill.cpp
  src/design/direction.cpp
  src/design/board.cpp
  src/design/bring_up.cpp
  src/design/feasibility_map.cpp
  src/design/vco_range.cpp
  src/design/disc_sensitivity.cpp
  src/design/work_budget.cpp
  src/design/verification.cpp
  src/design/vco_sizing.cpp
  src/design/complete_design.cpp
  src/design/search_space.cpp
  src/design/constraints.cpp
  src/design/objective.cpp
  src/design/eseries_snap.cpp
  src/design/topology_search.cpp
  src/design/selection.cpp
  src/design/validation.cpp
  src/design/verdict.cpp
  src/design/netlist_stimulus.cpp
  src/design/designer.cpp
  src/design/nlopt_minimizer.cpp
  src/report/design_text.cpp
  src/report/check_output.cpp
  src/report/sim_output.cpp
  src/report/file_output.cpp
  src/report/spice_netlist.cpp
  src/report/design_json.cpp
  src/report/bom_csv.cpp
  src/report/kicad_netlist.cpp
  src/report/method_table_output.cpp
  src/report/kicad_schematic.cpp
  src/report/schematic_svg.cpp
  src/report/feasibility_map_svg.cpp
  src/report/report_markdown.cpp
  src/report/report_bench.cpp
  src/report/report_board.cpp
  src/report/verify_output.cpp
  src/report/report_plots.cpp
  src/report/design_summary.cpp
  src/report/design_files.cpp
  src/report/svg_plot.cpp
  src/report/report_html.cpp
  src/cli/commands.cpp
  src/cli/command_support.cpp
  src/cli/flags.cpp
  src/cli/check_command.cpp
  src/cli/design_command.cpp
  src/cli/simulate_command.cpp
  src/cli/verify_command.cpp
  ${TACHOPLL_EMBEDDED})
target_include_directories(tachopll_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(tachopll_core PUBLIC nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen
                                           NLopt::nlopt Threads::Threads)
target_compile_definitions(tachopll_core PRIVATE TACHOPLL_VERSION="${PROJECT_VERSION}")

add_executable(tachopll src/cli/main.cpp)
target_link_libraries(tachopll PRIVATE tachopll_core)

add_executable(fit_vco_law tools/fit_vco_law.cpp)
target_link_libraries(fit_vco_law PRIVATE tachopll_core)

if(TACHOPLL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_executable(sim_bench bench/sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE tachopll_core)

add_executable(design_bench bench/design_bench.cpp)
target_link_libraries(design_bench PRIVATE tachopll_core)

add_executable(fidelity_bench bench/fidelity_bench.cpp)
target_link_libraries(fidelity_bench PRIVATE tachopll_core)

if(TACHOPLL_FUZZ)
  foreach(target spec_fuzzer profile_csv_fuzzer design_file_fuzzer json_text_fuzzer)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE tachopll_core)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
