# Fuzz targets (targets.txt). Two builds use them:
#  - the normal build (GCC) makes facet_fuzz_replay_<target>: the harness with a plain main (FuzzReplay.cpp) that
#    runs every seed and every kept crash input once; ctest runs it (fuzz.replay.<target>), in the sanitizer
#    preset too, so a fixed crash stays fixed;
#  - FACET_FUZZ=ON (clang 14 with libFuzzer, configured by tools/fuzz.sh) makes facet_fuzz_<target>, the
#    coverage-guided fuzzers, and nothing else of the engine but core, ecs and content.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/targets.txt" facet_fuzz_lines REGEX "^[a-z]")
foreach(line IN LISTS facet_fuzz_lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(POP_FRONT fields name harness extension)
  if(FACET_FUZZ)
    set(target facet_fuzz_${name})
    add_executable(${target} ${harness} FuzzInput.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target facet_fuzz_replay_${name})
    add_executable(${target} ${harness} FuzzInput.cpp FuzzReplay.cpp)
    set(inputs "")
    foreach(dir IN LISTS fields)
      list(APPEND inputs "${PROJECT_SOURCE_DIR}/${dir}")
    endforeach()
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
      list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    endif()
    add_test(NAME fuzz.replay.${name} COMMAND ${target} ${inputs})
    # In sanitizer builds, the leaks tests/lsan.supp names (inside Debian's libraries) are not Facet's; the
    # full unwind lets the suppressions see their frames.
    set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 300
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp;ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
  endif()
  if(harness STREQUAL "FuzzInputFiles.cpp")
    # The input readers live in the runtime, which the fuzz build does not make (it needs GL): their sources
    # are compiled into the target, with what they need (core, nlohmann-json).
    target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/runtime/src/input/Input.cpp"
                                     "${PROJECT_SOURCE_DIR}/runtime/src/input/InputMap.cpp"
                                     "${PROJECT_SOURCE_DIR}/runtime/src/input/InputScript.cpp")
    target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/runtime/include")
    target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
    if(name STREQUAL "input_script")
      target_compile_definitions(${target} PRIVATE FACET_FUZZ_INPUT_SCRIPT=1)
    endif()
  endif()
  target_link_libraries(${target} PRIVATE facet::content)
  if(NOT extension STREQUAL "-")
    target_compile_definitions(${target} PRIVATE FACET_FUZZ_EXTENSION="${extension}")
  endif()
endforeach()
