# Only with -DWCMPS_FUZZ=ON and clang: the case loader under libFuzzer, ASan and UBSan.
add_executable(case_loader_fuzz case_loader_fuzz.cpp)
target_link_libraries(case_loader_fuzz PRIVATE wcmps)
target_compile_options(case_loader_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(case_loader_fuzz PRIVATE -fsanitize=fuzzer)
