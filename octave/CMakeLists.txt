# The Octave/MATLAB MEX gateway (docs/octave.md): built with `mkoctfile --mex` when
# Octave's development files are installed (Debian octave, liboctave-dev), skipped with
# a message otherwise. The gateway links the shared libleapflap (rpath to this build)
# and cJSON; the .m wrappers are copied beside it.
find_program(LEAPFLAP_MKOCTFILE mkoctfile)
find_program(LEAPFLAP_OCTAVE_CLI octave-cli)
if(LEAPFLAP_SANITIZE)
  # an ASan libleapflap cannot be loaded into an Octave built without ASan
  message(STATUS "leapflap: Octave MEX gateway skipped in the sanitizer build")
  return()
endif()
if(NOT LEAPFLAP_MKOCTFILE OR NOT LEAPFLAP_OCTAVE_CLI)
  message(STATUS "leapflap: Octave MEX gateway skipped (no mkoctfile / octave-cli)")
  return()
endif()
file(GLOB LF_OCT_M CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.m)
set(LF_OCT_OUT ${CMAKE_CURRENT_BINARY_DIR}/leapflap_mex.mex)
add_custom_command(OUTPUT ${LF_OCT_OUT}
  COMMAND ${LEAPFLAP_MKOCTFILE} --mex
    -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/leapflap_mex.c
    -L$<TARGET_FILE_DIR:leapflap> -lleapflap -lcjson
    -Wl,-rpath,$<TARGET_FILE_DIR:leapflap>
    -o ${LF_OCT_OUT}
  COMMAND ${CMAKE_COMMAND} -E copy ${LF_OCT_M} ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/leapflap_mex.c ${LF_OCT_M} leapflap
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "mkoctfile --mex octave/leapflap_mex.c"
  VERBATIM)
add_custom_target(leapflap_octave ALL DEPENDS ${LF_OCT_OUT})
if(BUILD_TESTING AND NOT LEAPFLAP_SANITIZE)
  add_test(NAME octave_mex
    COMMAND ${LEAPFLAP_OCTAVE_CLI} --no-gui --norc --quiet
      --eval "addpath('${CMAKE_CURRENT_BINARY_DIR}'); cd('${PROJECT_SOURCE_DIR}/tests/octave'); test_leapflap('$<TARGET_FILE:leapflap_cli>', '${PROJECT_SOURCE_DIR}')")
  set_tests_properties(octave_mex PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=2")
endif()
