# libFuzzer targets, one per file: fuzz/<name>_fuzzer.cpp -> executable <name>_fuzzer, seeded by
# fuzz/corpus/<name>/ (scripts/fuzz.sh runs them). Only with FOOTHOLD_FUZZ=ON (clang).
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp)
foreach(source ${FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  foothold_set_target_options(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE foothold)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# make_seeds: writes the committed synthetic seeds, and derives seeds from real clouds at run time
# (tools/make_seeds.cpp).
add_executable(make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_seeds.cpp)
foothold_set_target_options(make_seeds)
target_link_libraries(make_seeds PRIVATE foothold)
target_include_directories(make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/lzf_reference.h
