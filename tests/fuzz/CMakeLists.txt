# libFuzzer targets, one per reader of outside input (docs/reliability.md). Built with
# PIVOT_FUZZ=ON, as the asan preset does; scripts/fuzz runs them for a while each.

function(pivot_add_fuzzer name)
  add_executable(fuzz_${name} ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(fuzz_${name} PRIVATE pivot_planner)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE PIVOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Each seed once: quick, and it keeps the seeds readable without a finding.
  add_test(NAME fuzz_${name}_seeds
    COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_${name}_seeds PROPERTIES LABELS fuzz)
  # Inputs that once crashed the target (tests/fuzz/crashes/<name>): fixed bugs stay fixed.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
    add_test(NAME fuzz_${name}_crashes
      COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
    set_tests_properties(fuzz_${name}_crashes PROPERTIES LABELS fuzz)
  endif()
endfunction()

pivot_add_fuzzer(scene SceneFuzz.cpp)
pivot_add_fuzzer(plan PlanFuzz.cpp)
pivot_add_fuzzer(trace TraceFuzz.cpp)
pivot_add_fuzzer(motion MotionFuzz.cpp)
pivot_add_fuzzer(gui_script GuiScriptFuzz.cpp ${PROJECT_SOURCE_DIR}/app/gui/GuiScript.cpp)
pivot_add_fuzzer(steer_line SteerLineFuzz.cpp ${PROJECT_SOURCE_DIR}/app/commands/SteerLine.cpp)
