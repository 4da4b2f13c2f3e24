# The Python package `leapflap` (cffi ABI mode over libleapflap; docs/python.md).
# Optional: needs a python3 with cffi and numpy (Debian python3-cffi, python3-numpy);
# without them it is skipped with a message. Debian's interpreter (/usr/bin/python3)
# is preferred over one earlier on PATH, since the Debian modules live there.
find_program(LEAPFLAP_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(LEAPFLAP_PYTHON NAMES python3)
set(LF_PY_OK OFF)
if(LEAPFLAP_PYTHON)
  execute_process(COMMAND ${LEAPFLAP_PYTHON} -c
    "import sys, cffi, numpy; print('%d.%d' % sys.version_info[:2])"
    OUTPUT_VARIABLE LF_PY_VER OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE LF_PY_RC ERROR_QUIET)
  if(LF_PY_RC EQUAL 0)
    set(LF_PY_OK ON)
  endif()
endif()
if(NOT LF_PY_OK)
  message(STATUS "leapflap: Python package skipped (no python3 with cffi and numpy)")
  return()
endif()
set(LEAPFLAP_PYTHON_INSTALL_DIR "lib/python${LF_PY_VER}/site-packages" CACHE STRING
  "Where `cmake --install` puts the Python package, relative to the prefix")

set(LF_PY_SOURCES __init__.py _ffi.py)
# build tree: build/<type>/python/leapflap, importable with PYTHONPATH=build/<type>/python
foreach(f ${LF_PY_SOURCES})
  configure_file(leapflap/${f} ${CMAKE_CURRENT_BINARY_DIR}/leapflap/${f} COPYONLY)
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/leapflap/_paths.py CONTENT
  "# written by CMake: the library of this build tree\nLIBRARY = \"$<TARGET_FILE:leapflap>\"\n")
# install: the library found relative to the package, so the prefix may move
file(RELATIVE_PATH LF_PY_LIBREL "${CMAKE_INSTALL_PREFIX}/${LEAPFLAP_PYTHON_INSTALL_DIR}/leapflap"
  "${CMAKE_INSTALL_FULL_LIBDIR}/libleapflap.so.0")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
  "# written by CMake: the installed library, relative to this package\nLIBRARY = \"${LF_PY_LIBREL}\"\n")
foreach(f ${LF_PY_SOURCES})
  install(FILES leapflap/${f} DESTINATION ${LEAPFLAP_PYTHON_INSTALL_DIR}/leapflap)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
  DESTINATION ${LEAPFLAP_PYTHON_INSTALL_DIR}/leapflap)

# the pytest suite (python3-pytest); any exit but 0 fails, including 5 ("no tests
# collected"). Not under the sanitizers: an ASan library cannot be dlopen()ed into an
# interpreter built without ASan.
if(BUILD_TESTING AND NOT LEAPFLAP_SANITIZE)
  add_test(NAME python_pytest
    COMMAND ${LEAPFLAP_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LEAPFLAP_CLI=$<TARGET_FILE:leapflap_cli>;LEAPFLAP_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2"
    TIMEOUT 120)
endif()
