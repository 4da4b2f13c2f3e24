# libFuzzer targets (configure with -DCMAKE_C_COMPILER=clang -DLEAPFLAP_FUZZ=ON).
add_executable(fuzz_config fuzz_config.c)
target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_config PRIVATE leapflap_static PkgConfig::GSL PkgConfig::INIH
  SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})

# The sweep's manifest and chunk readers (cli/sweep_store.c and what it uses).
foreach(t fuzz_sweep_manifest fuzz_sweep_chunk)
  add_executable(${t} fuzz_sweep_store.c ${PROJECT_SOURCE_DIR}/cli/sweep_store.c
    ${PROJECT_SOURCE_DIR}/cli/outfile.c ${PROJECT_SOURCE_DIR}/cli/cli.c
    ${PROJECT_SOURCE_DIR}/cli/checksum.c ${PROJECT_SOURCE_DIR}/cli/json.c)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/cli ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE leapflap_static ZLIB::ZLIB PkgConfig::CJSON PkgConfig::GSL
    PkgConfig::INIH SUNDIALS::cvode SUNDIALS::nvecserial OpenMP::OpenMP_C ${M_LIB})
endforeach()
target_compile_definitions(fuzz_sweep_manifest PRIVATE LF_FUZZ_MANIFEST=1)
