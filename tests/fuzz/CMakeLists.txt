# libFuzzer target for the document loader (configure with the `fuzz` preset: clang).
add_executable(fuzz_document_loader fuzz_document_loader.cpp)
target_link_libraries(fuzz_document_loader PRIVATE nereid_model)
target_compile_options(fuzz_document_loader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_document_loader PRIVATE -fsanitize=fuzzer,address,undefined)
