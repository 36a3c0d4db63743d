# Test suites. Every test runs through ctest; GL tests use a headless EGL context (llvmpipe on CI), so they
# need no display. GL-debug builds (the ci preset) fail any test that triggers a GL error.
include(GoogleTest)

# Real test content made by others (Khronos glTF samples, malformed glTF, HDR environments) is vendored in
# tests/assets/ with its licences, so a clone alone passes its tests.
set(FACET_TEST_ASSETS "${CMAKE_CURRENT_SOURCE_DIR}/assets")
# ... and nothing in the build, the tests, the tools or CI may reach outside the repository for it again. (The
# pattern is spelt so that this file does not match itself.)
add_test(NAME repo.self_contained
  COMMAND sh -c "! grep -rInE '[.][.]/shar[e]d' CMakeLists.txt CMakePresets.json cmake tests tools .ci core ecs content render runtime editor"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(repo.self_contained PROPERTIES LABELS "unit")
# Binding points and texture units are names from one table (render/include/facet/render/GpuLayouts.hpp): no
# shader declares a literal binding and no render code binds to a literal one.
add_test(NAME repo.bindings_declared_once
  COMMAND sh -c "! grep -rnE 'binding *= *[0-9]' render/shaders && ! grep -rnE 'bind(Texture|Image|StorageBuffer|UniformBuffer)\\([0-9]' render/src core runtime editor"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(repo.bindings_declared_once PROPERTIES LABELS "unit")
# docs/game.md's code is examples/hello/, quoted verbatim: the guide shows what the tests build and run.
add_test(NAME docs.game_guide_quotes_examples
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/package/docs-quote-examples.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(docs.game_guide_quotes_examples PROPERTIES LABELS "unit")

add_library(facet_test_support STATIC support/GlTestContext.cpp support/GoldenSpec.cpp support/ImageCompare.cpp
            support/TempDir.cpp)
target_include_directories(facet_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(facet_test_support PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(facet_test_support PUBLIC facet::runtime facet::bench GTest::gtest OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
facet_warnings(facet_test_support)

# facet_test(<name> SOURCES ... [LABELS ...] [OWN_MAIN]): OWN_MAIN when a source defines main() itself.
function(facet_test name)
  cmake_parse_arguments(T "OWN_MAIN" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE facet_test_support)
  if(NOT T_OWN_MAIN)
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
  target_compile_definitions(${name} PRIVATE
    FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FACET_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
    FACET_CLI_PATH="$<TARGET_FILE:facet>"
    FACET_TEST_ASSETS_DIR="${FACET_TEST_ASSETS}")
  facet_warnings(${name})
  target_compile_options(${name} PRIVATE -Wno-double-promotion)  # tests mix float and double freely
  # Every parameterised suite has a name generator, so the names say which case; the values are not repeated.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_LIST ${name}_TESTS NO_PRETTY_VALUES)
  # gtest_discover_tests (CMake 3.25) flattens list-valued properties, so labels are set by a second include
  # file that ctest reads after the discovered tests.
  set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${label_script}"
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
endfunction()

file(GLOB core_tests CONFIGURE_DEPENDS unit/core/*.cpp)
file(GLOB ecs_tests CONFIGURE_DEPENDS unit/ecs/*.cpp)
file(GLOB content_tests CONFIGURE_DEPENDS unit/content/*.cpp)
file(GLOB render_tests CONFIGURE_DEPENDS unit/render/*.cpp)
file(GLOB runtime_tests CONFIGURE_DEPENDS unit/runtime/*.cpp)
facet_test(facet_core_tests SOURCES ${core_tests} LABELS unit)
facet_test(facet_ecs_tests SOURCES ${ecs_tests} LABELS unit)
facet_test(facet_content_tests SOURCES ${content_tests} LABELS unit)
# Deep-texture tests write 16-bit files directly.
target_link_libraries(facet_content_tests PRIVATE OpenImageIO::OpenImageIO)
facet_test(facet_runtime_tests SOURCES ${runtime_tests} LABELS "unit;cli")
add_dependencies(facet_runtime_tests facet)

# The fuzz targets' inputs replayed without a fuzzer (seed corpora and fixed crashes; tests/fuzz/).
add_subdirectory(fuzz)

# Tests that render in-process (GL contexts in the test process). The sanitizer preset leaves them out
# (FACET_GPU_TESTS=OFF): the GL driver's own allocations drown LeakSanitizer, and the engine code they cover runs
# under the sanitizers through the CLI tests.
if(FACET_GPU_TESTS)
  facet_test(facet_render_tests SOURCES ${render_tests} LABELS "unit;gpu")
  # Render tests reach the renderer's internal units (render/internal/) through their own target, never render/src.
  target_link_libraries(facet_render_tests PRIVATE OpenImageIO::OpenImageIO facet::render_internal)
  # The reference path tracer, and the real-time frame against it (which renders in-process). Not under the
  # sanitizers: Embree is a prebuilt, uninstrumented library with its own threads and allocators.
  file(GLOB reference_tests CONFIGURE_DEPENDS unit/reference/*.cpp)
  facet_test(facet_reference_tests SOURCES ${reference_tests} LABELS "unit;gpu")
  target_link_libraries(facet_reference_tests PRIVATE facet::reference)
  # The application layer (runtime::App) in-process: headless contexts of its own, hot reload, scripted runs.
  facet_test(facet_app_tests SOURCES unit/app/AppTest.cpp LABELS "unit;gpu")
  facet_test(facet_capture_tests SOURCES capture/CaptureTest.cpp LABELS "capture;gpu" OWN_MAIN)
  # 10,000 frames of loading, rendering and unloading: outside the default run (ctest --preset soak).
  facet_test(facet_soak_tests SOURCES soak/SoakTest.cpp LABELS "soak;gpu")
  # One test per tests/golden/*.json: relink (and so re-discover the tests) whenever that set changes.
  file(GLOB golden_specs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/golden/*.json")
  set_property(TARGET facet_capture_tests APPEND PROPERTY LINK_DEPENDS ${golden_specs})

  # Goldens are only ever rewritten on request: `cmake --build --preset ci --target update-goldens`. Only this
  # target passes --update-goldens; under ctest the capture tests can only compare.
  # The sample game's golden (tests/golden/examples/) is its own scripted run's last frame, rewritten here too.
  add_custom_target(update-goldens
    COMMAND $<TARGET_FILE:facet_capture_tests> --update-goldens
    COMMAND $<TARGET_FILE:lantern> --headless --size 320x180 --script $<TARGET_FILE_DIR:lantern>/lantern-data/win.json
            --capture "${CMAKE_CURRENT_SOURCE_DIR}/golden/examples/lantern_win_320x180.png"
    DEPENDS facet_capture_tests lantern
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "Re-rendering every golden image in tests/golden/ (review the diff before committing)")

  # The sample game (examples/) as a game project builds it. examples.lantern plays the in-tree build to its
  # win; package.find_package installs this build to a temporary prefix and builds examples/ against it with
  # find_package(Facet), then plays that. (The add_subdirectory consumer, at -O3, is tools/test-consumers.sh:
  # it rebuilds the engine, so CI runs it, not ctest.) They render in a subprocess, headless; not under the
  # sanitizers, whose flags a separately configured consumer would not have.
  add_executable(facet_golden_compare support/GoldenCompareMain.cpp)
  target_link_libraries(facet_golden_compare PRIVATE facet_test_support)
  facet_warnings(facet_golden_compare)
  set(lantern_golden "${CMAKE_CURRENT_SOURCE_DIR}/golden/examples/lantern_win_320x180.json")
  add_test(NAME examples.lantern
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/package/play-lantern.sh" $<TARGET_FILE:lantern> $<TARGET_FILE:facet>
            $<TARGET_FILE:facet_golden_compare> "${PROJECT_BINARY_DIR}/test-output/examples" "${lantern_golden}")
  set_tests_properties(examples.lantern PROPERTIES LABELS "examples;gpu" TIMEOUT 300 SKIP_RETURN_CODE 77)
  add_test(NAME examples.hello
    COMMAND sh -c "$<TARGET_FILE:hello> '${PROJECT_SOURCE_DIR}/examples/hello/scene.json' --headless --frames 30 | grep -qx 'hello: 30 frames'")
  set_tests_properties(examples.hello PROPERTIES LABELS "examples;gpu" TIMEOUT 120)
  # Lantern's own editor opens the level, which holds the game's components (the stock editor refuses them).
  if(TARGET lantern-editor)
    add_test(NAME examples.lantern_editor
      COMMAND sh -c "$<TARGET_FILE:lantern-editor> --headless --frames 3 --select Player --screenshot lantern-editor.png && test -s lantern-editor.png"
      WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
    set_tests_properties(examples.lantern_editor PROPERTIES LABELS "examples;editor;gpu" TIMEOUT 120)
  endif()
  add_test(NAME package.find_package
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/package/find-package-consumer.sh" "${PROJECT_BINARY_DIR}"
            "${PROJECT_BINARY_DIR}/package-consumer" "${PROJECT_SOURCE_DIR}" $<TARGET_FILE:facet_golden_compare>)
  set_tests_properties(package.find_package PROPERTIES LABELS "package;gpu" TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# The editor's undo machinery on a bare registry: no GL, so the sanitizer build runs it too. It reaches the
# editor's scene operations (editor/src/SceneEdits.hpp), which are not part of the module's public headers.
if(FACET_BUILD_EDITOR)
  facet_test(facet_editor_unit_tests SOURCES unit/editor/HistoryTest.cpp LABELS "unit;editor")
  target_link_libraries(facet_editor_unit_tests PRIVATE facet::editor)
  target_include_directories(facet_editor_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/editor/src")
endif()

# The editor driven through its UI, headless (EGL): clicks, drags, keys and text fed to Dear ImGui frame by frame.
if(FACET_BUILD_EDITOR AND FACET_GPU_TESTS)
  facet_test(facet_editor_tests SOURCES unit/editor/EditorTest.cpp LABELS "editor;gpu")
  target_link_libraries(facet_editor_tests PRIVATE facet::editor)
  # The editor's golden screenshot is rewritten with the others (update-goldens): the test writes it instead of
  # comparing when FACET_UPDATE_EDITOR_GOLDEN is set, which only this target does.
  add_custom_target(update-editor-golden
    COMMAND "${CMAKE_COMMAND}" -E env FACET_UPDATE_EDITOR_GOLDEN=1 $<TARGET_FILE:facet_editor_tests>
            --gtest_filter=EditorTest.TheEditorMatchesItsGoldenScreenshot
    DEPENDS facet_editor_tests
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  add_dependencies(update-goldens update-editor-golden)
endif()

# The editor end to end in a real (virtual) X window: opens the showcase, draws three frames with its UI and
# writes a screenshot, failing on any GL error.
# A missing xvfb-run is a configure error, not a test that silently disappears.
if(FACET_BUILD_EDITOR AND FACET_GPU_TESTS)
  find_program(FACET_XVFB_RUN xvfb-run)
  if(NOT FACET_XVFB_RUN)
    facet_missing("xvfb-run for the editor's end-to-end test (or configure with -DFACET_BUILD_EDITOR=OFF)" "xvfb xauth")
  endif()
  add_test(NAME editor.smoke
    COMMAND sh -c "rm -f editor-smoke.png editor-smoke.status; ${FACET_XVFB_RUN} -a -s '-screen 0 1280x720x24' sh -c '$<TARGET_FILE:facet-editor> showcase --select \"Spot light\" --frames 3 --screenshot editor-smoke.png; echo $? > editor-smoke.status'; test \"$(cat editor-smoke.status)\" = 0 && test -s editor-smoke.png"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
  # Under xvfb-run the tests judge their program's own exit status, written to a file: xvfb-run's clean-up can
  # fail after the program passed ("problem while cleaning up temporary directory", exit 5: seen here once in
  # six runs). And they never run at once: two `xvfb-run -a` starting together race for one display number.
  set_tests_properties(editor.smoke PROPERTIES LABELS "editor;gpu" TIMEOUT 120 RESOURCE_LOCK xvfb)
  # The App's window path (GLFW context, input callbacks, real-time frames, present): Lantern for 20 frames in
  # a virtual X window, no input, so the run ends unwon (exit status 3) and without a GL error.
  add_test(NAME examples.lantern.window
    COMMAND sh -c "rm -f lantern-window.status; ${FACET_XVFB_RUN} -a -s '-screen 0 1280x720x24' sh -c '$<TARGET_FILE:lantern> --frames 20; echo $? > lantern-window.status'; test \"$(cat lantern-window.status)\" = 3"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
  set_tests_properties(examples.lantern.window PROPERTIES LABELS "examples;gpu" TIMEOUT 120 RESOURCE_LOCK xvfb)
endif()

# Benchmarks (Google Benchmark): built with the tests, run by hand, never timed in ctest.
add_executable(facet_ecs_bench bench/EcsBench.cpp bench/BenchMain.cpp)
target_link_libraries(facet_ecs_bench PRIVATE facet::ecs benchmark::benchmark)
facet_warnings(facet_ecs_bench)
target_compile_options(facet_ecs_bench PRIVATE -Wno-double-promotion)
# A smoke run (one short repetition of every case) keeps the benchmark code from rotting; it asserts nothing
# about time.
add_test(NAME bench.ecs.smoke COMMAND facet_ecs_bench --benchmark_min_time=0.001 --benchmark_filter=10000|Propagate)
set_tests_properties(bench.ecs.smoke PROPERTIES LABELS "bench" TIMEOUT 300)

add_executable(facet_content_bench bench/ContentBench.cpp bench/BenchMain.cpp)
target_link_libraries(facet_content_bench PRIVATE facet::content benchmark::benchmark)
target_compile_definitions(facet_content_bench PRIVATE FACET_TEST_ASSETS_DIR="${FACET_TEST_ASSETS}")
facet_warnings(facet_content_bench)
add_test(NAME bench.content.smoke COMMAND facet_content_bench --benchmark_min_time=0.001 --benchmark_filter=256|Import)
set_tests_properties(bench.content.smoke PROPERTIES LABELS "bench" TIMEOUT 300)

# The editor's picking (a reference::RayQuery per click).
add_executable(facet_pick_bench bench/PickBench.cpp bench/BenchMain.cpp)
target_link_libraries(facet_pick_bench PRIVATE facet::reference facet::content benchmark::benchmark)
facet_warnings(facet_pick_bench)
add_test(NAME bench.pick.smoke COMMAND facet_pick_bench --benchmark_min_time=0.001 --benchmark_filter=Showcase|/10$)
set_tests_properties(bench.pick.smoke PROPERTIES LABELS "bench" TIMEOUT 300)
