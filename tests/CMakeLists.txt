# Every tests/test_*.c is one test program, linked against the static library
# so that internal functions (src/<stage>/*.h) can be tested too.
file(GLOB LF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${LF_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${LF_WARN})
  target_compile_definitions(${name} PRIVATE
    LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LF_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    LF_CLI_PATH="$<TARGET_FILE:leapflap_cli>")
  target_link_libraries(${name} PRIVATE leapflap_static PkgConfig::GSL PkgConfig::INIH
    PkgConfig::NLOPT SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS unit)
endforeach()
# test_plot exercises the CLI's figure wrapper: it compiles cli/plot.c itself.
if(TARGET test_plot)
  target_sources(test_plot PRIVATE ${PROJECT_SOURCE_DIR}/cli/plot.c)
  target_include_directories(test_plot PRIVATE ${PROJECT_SOURCE_DIR}/cli)
  target_link_libraries(test_plot PRIVATE PkgConfig::PLPLOT)
  target_compile_definitions(test_plot PRIVATE LF_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/plot_out")
endif()
# test_mjcf loads the leap stage's MJCF export with MuJoCo (Debian libmujoco-dev).
if(TARGET test_mjcf)
  find_library(MUJOCO_LIB mujoco REQUIRED)
  target_link_libraries(test_mjcf PRIVATE ${MUJOCO_LIB})
endif()

# Shell-driven tests: every tests/cli/*.sh gets the CLI path and the source dir.
file(GLOB LF_SH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(sh ${LF_SH_TESTS})
  get_filename_component(name ${sh} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${sh} $<TARGET_FILE:leapflap_cli> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/work_${name})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 900 LABELS cli)
endforeach()
# The report in headless Chromium: needs the browser (install-deps.sh --with-browser; the test
# fails, never skips, when it is missing); off in the sanitizer build (LEAPFLAP_BROWSER_TESTS=OFF,
# label nosanitize), where tests/cli/report_cli.sh covers the report code instead.
if(TEST cli_report_browser)
  set_tests_properties(cli_report_browser PROPERTIES LABELS "cli;browser;nosanitize")
  if(NOT LEAPFLAP_BROWSER_TESTS)
    set_tests_properties(cli_report_browser PROPERTIES DISABLED TRUE)
  endif()
endif()

# Every example config must run (the examples are what users start from).
file(GLOB LF_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.ini)
foreach(ini ${LF_EXAMPLES})
  get_filename_component(name ${ini} NAME_WE)
  add_test(NAME example_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh $<TARGET_FILE:leapflap_cli> ${ini}
      ${CMAKE_CURRENT_BINARY_DIR}/example_${name})
  set_tests_properties(example_${name} PROPERTIES TIMEOUT 900 LABELS example)
endforeach()

# The prefix policy (docs/symbols.md) on the built libraries and the CLI's objects, and a
# self-test that the checker reports each kind of violation.
add_test(NAME symbol_policy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/symbols/check_symbols.sh ${CMAKE_NM} ${CMAKE_C_COMPILER}
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include $<TARGET_FILE:leapflap_static>
    $<TARGET_FILE:leapflap>
    $<TARGET_OBJECTS:leapflap_cli>
  COMMAND_EXPAND_LISTS)
add_test(NAME symbol_policy_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/symbols/selftest.sh ${CMAKE_NM} ${CMAKE_C_COMPILER}
    ${CMAKE_AR} ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
    $<TARGET_OBJECTS:leapflap_cli>
  COMMAND_EXPAND_LISTS)
set_tests_properties(symbol_policy symbol_policy_selftest PROPERTIES TIMEOUT 120 LABELS unit)

# The C harness itself: a test function without checks, or a program without tests, fails.
add_executable(lf_test_vacuous ${CMAKE_CURRENT_SOURCE_DIR}/harness/vacuous.c)
target_include_directories(lf_test_vacuous PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(lf_test_vacuous PRIVATE ${LF_WARN})
target_link_libraries(lf_test_vacuous PRIVATE ${M_LIB})
add_test(NAME harness_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/selftest.sh $<TARGET_FILE:lf_test_vacuous>)
set_tests_properties(harness_selftest PROPERTIES TIMEOUT 60 LABELS unit)
