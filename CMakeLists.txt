cmake_minimum_required(VERSION 3.25)
project(leapflap VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# POSIX and BSD extras (M_PI, mkdir, open_memstream) on top of strict C17.
add_compile_definitions(_DEFAULT_SOURCE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LEAPFLAP_WERROR "Treat warnings as errors" OFF)
option(LEAPFLAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LEAPFLAP_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(LEAPFLAP_MPI "Build MPI support into the CLI sweep" ON)
option(LEAPFLAP_BROWSER_TESTS "Run the headless-Chromium report test" ON)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# NLopt (Debian libnlopt-dev) for `leapflap optimize`; only src/optim/nlopt_iface.c includes it
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
# zlib: CRC-32 of the sweep's chunk files (CLI only, behind cli/checksum.h)
find_package(ZLIB REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial)
find_package(OpenMP REQUIRED COMPONENTS C)
find_library(M_LIB m)
# glibc's vector math library (numeric/vmath.c: AVX2 atan2, sin, cos, exp, log on x86-64)
# (without it, on other processors or C libraries: libm's scalar functions)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_SIZEOF_VOID_P EQUAL 8)
  find_library(MVEC_LIB mvec)
endif()
if(MVEC_LIB)
  set(M_LIB ${MVEC_LIB} ${M_LIB})
  set(LF_PC_MVEC " -lmvec")
else()
  add_compile_definitions(LF_NO_MVEC)
endif()

set(LF_WARN -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wno-unused-parameter)
if(LEAPFLAP_WERROR)
  list(APPEND LF_WARN -Werror)
endif()
if(LEAPFLAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the library: every .c under src/ ---------------------------------------
file(GLOB_RECURSE LF_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.c)
# The strip kernel (src/aero/strip_block.c, and the wing around it) and the integrators'
# vector arithmetic (src/ode/nvec_ops.c) are written for the vectoriser: no errno from
# sqrt (its arguments are sums of squares), no floating-point traps assumed (a select of
# two computed values may then be a blend; the kernel never enables traps), no FMA
# contraction (its two compilations give the same bits) and, with GCC, the vectoriser's
# cost model instead of -O2's "very cheap" one. On x86-64, where CMake also found
# libmvec (one run-time switch, lfi_num_vmath_vectorised, turns on the whole vector path), the
# kernel and the vector arithmetic are compiled a second time for AVX2 (strip_block_avx2.c,
# nvec_ops_avx2.c; LF_AVX2_VARIANTS), chosen at run time (mst.c, nvec.c). Apart from
# -ffp-contract=off, which forbids the fused multiply-adds that clang would otherwise
# form on processors with FMA (GCC does not contract in ISO C mode), none of these flags
# changes a computed value (unlike -ffast-math, which is not used).
set(LF_KERNEL_FLAGS -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  list(APPEND LF_KERNEL_FLAGS -ftree-vectorize -fvect-cost-model=dynamic)
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/aero/strip_block.c
  ${PROJECT_SOURCE_DIR}/src/aero/wing.c ${PROJECT_SOURCE_DIR}/src/ode/nvec_ops.c
  ${PROJECT_SOURCE_DIR}/src/aero/uvlm.c
  PROPERTIES COMPILE_OPTIONS "${LF_KERNEL_FLAGS}")
include(CheckCCompilerFlag)
check_c_compiler_flag(-mavx2 LF_HAVE_MAVX2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND LF_HAVE_MAVX2 AND MVEC_LIB)
  add_compile_definitions(LF_AVX2_VARIANTS)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/aero/strip_block_avx2.c
    ${PROJECT_SOURCE_DIR}/src/ode/nvec_ops_avx2.c
    PROPERTIES COMPILE_OPTIONS "${LF_KERNEL_FLAGS};-mavx2")
endif()
# The version, set once in project() above: include/leapflap/version.h is generated.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/leapflap/version.h @ONLY)
add_library(leapflap_obj OBJECT ${LF_LIB_SOURCES})
target_include_directories(leapflap_obj PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(leapflap_obj PRIVATE LEAPFLAP_BUILD)
target_compile_options(leapflap_obj PRIVATE ${LF_WARN} -fvisibility=hidden)
target_link_libraries(leapflap_obj PUBLIC PkgConfig::GSL PkgConfig::INIH PkgConfig::NLOPT
  SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})

add_library(leapflap SHARED $<TARGET_OBJECTS:leapflap_obj>)
add_library(leapflap_static STATIC $<TARGET_OBJECTS:leapflap_obj>)
foreach(t leapflap leapflap_static)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PRIVATE PkgConfig::GSL PkgConfig::INIH PkgConfig::NLOPT
    SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})
endforeach()
set_target_properties(leapflap PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME leapflap)
set_target_properties(leapflap_static PROPERTIES OUTPUT_NAME leapflap EXPORT_NAME leapflap_static)

# ---- the command-line tool ----------------------------------------------------
# Three targets, all clients of the public API only (include/leapflap; src/ is not on
# their include path):
# - leapflap_cliutil: the CLI's common options, messages, JSON and atomic output files
#   (cli/cli.c, json.c, outfile.c);
# - leapflap_report: the HTML report and the figures (cli/report*.c, cli/plot.c), kept
#   out of the library's core because of PLplot's global state; it renders the results
#   and comparison rows of the reproduction module (include/leapflap/repro.h);
# - the executable: every other .c under cli/ (the commands).
set(LF_CLIUTIL_SOURCES ${PROJECT_SOURCE_DIR}/cli/cli.c ${PROJECT_SOURCE_DIR}/cli/json.c
  ${PROJECT_SOURCE_DIR}/cli/outfile.c)
add_library(leapflap_cliutil STATIC ${LF_CLIUTIL_SOURCES})
target_include_directories(leapflap_cliutil PUBLIC ${PROJECT_SOURCE_DIR}/cli)
target_compile_options(leapflap_cliutil PRIVATE ${LF_WARN})
target_link_libraries(leapflap_cliutil PUBLIC leapflap_static PkgConfig::CJSON)
file(GLOB LF_REPORT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/report*.c)
list(APPEND LF_REPORT_SOURCES ${PROJECT_SOURCE_DIR}/cli/plot.c)
add_library(leapflap_report STATIC ${LF_REPORT_SOURCES})
target_compile_options(leapflap_report PRIVATE ${LF_WARN})
target_link_libraries(leapflap_report PUBLIC leapflap_cliutil PkgConfig::PLPLOT)
file(GLOB LF_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.c)
list(REMOVE_ITEM LF_CLI_SOURCES ${LF_CLIUTIL_SOURCES} ${LF_REPORT_SOURCES})
add_executable(leapflap_cli ${LF_CLI_SOURCES})
set_target_properties(leapflap_cli PROPERTIES OUTPUT_NAME leapflap)
# the CLI is a client of the public API only (include/leapflap): src/ is not on its path
target_include_directories(leapflap_cli PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_compile_options(leapflap_cli PRIVATE ${LF_WARN})
target_compile_definitions(leapflap_cli PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(leapflap_cli PRIVATE leapflap_report leapflap_cliutil leapflap_static
  PkgConfig::CJSON PkgConfig::PLPLOT PkgConfig::GSL PkgConfig::INIH PkgConfig::NLOPT
  SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})
target_link_libraries(leapflap_cli PRIVATE ZLIB::ZLIB)
if(LEAPFLAP_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    target_link_libraries(leapflap_cli PRIVATE MPI::MPI_C)
    target_compile_definitions(leapflap_cli PRIVATE LF_HAVE_MPI=1)
  endif()
endif()

# ---- install: headers, libraries, pkg-config, CMake package ------------------
install(DIRECTORY include/leapflap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/leapflap/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/leapflap)
install(TARGETS leapflap leapflap_static EXPORT leapflapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS leapflap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# relocatable: the prefix is found relative to the .pc file itself
file(RELATIVE_PATH LF_PC_REL "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
configure_file(cmake/leapflap.pc.in ${PROJECT_BINARY_DIR}/leapflap.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/leapflap.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/leapflapConfig.cmake.in
  ${PROJECT_BINARY_DIR}/leapflapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/leapflap)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/leapflapConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT leapflapTargets NAMESPACE leapflap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/leapflap)
install(FILES ${PROJECT_BINARY_DIR}/leapflapConfig.cmake ${PROJECT_BINARY_DIR}/leapflapConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/leapflap)
install(FILES docs/leapflap.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# ---- tests and benchmarks ----------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(LEAPFLAP_FUZZ)
  add_subdirectory(fuzz)
endif()
