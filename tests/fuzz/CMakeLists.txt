# libFuzzer build of the asset reader (`make fuzz`, clang only): every wedgebake library
# is instrumented through WEDGE_FUZZ's global flags; only this target links libFuzzer.
add_executable(asset_reader_fuzz asset_reader_fuzz.cpp)
target_link_libraries(asset_reader_fuzz PRIVATE wedge_formats)
target_link_options(asset_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
