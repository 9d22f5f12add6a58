# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer target for the packet parser (bytes from the network), run for a bounded time as a
# test (clang only). The protocol code is compiled again with coverage and sanitizers.
set(_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_executable(fuzz_packet_parser fuzz_packet_parser.cpp ../src/Packet.cpp ../src/Protocol.cpp)
target_include_directories(fuzz_packet_parser PRIVATE ../include)
target_link_libraries(fuzz_packet_parser PRIVATE marco_warnings)
target_compile_options(fuzz_packet_parser PRIVATE -fsanitize=fuzzer ${_sanitizers})
target_link_options(fuzz_packet_parser PRIVATE -fsanitize=fuzzer ${_sanitizers})
set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_packet_parser)
add_test(NAME fuzz.packet_parser
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
          $<TARGET_FILE:fuzz_packet_parser> -max_total_time=${MARCO_FUZZ_SECONDS} -seed=1
          -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1
          ${_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/packet_parser)
set_tests_properties(fuzz.packet_parser PROPERTIES TIMEOUT 300)
file(MAKE_DIRECTORY ${_corpus})
