# libFuzzer targets (HYDRO_FUZZ, clang; the sanitize preset): each reads its input as the file or
# text a program reads, and takes hydro::Error (bad input) as the expected outcome; a crash, an
# ASan / UBSan / LeakSanitizer report, another exception or a timeout is a finding. README.md
# beside this file says how to run them (ci/fuzz) and how a finding becomes a regression input.

# The snapshot target's seeds: small valid snapshots written by make_snapshot_seeds at build time.
add_executable(fuzz_make_snapshot_seeds make_snapshot_seeds.cpp)
target_link_libraries(fuzz_make_snapshot_seeds PRIVATE hydro_solver)
set(snapshot_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/snapshot)
add_custom_command(OUTPUT ${snapshot_seeds}/particles-1d.hdf5
                   COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
                           $<TARGET_FILE:fuzz_make_snapshot_seeds> ${snapshot_seeds}
                   DEPENDS fuzz_make_snapshot_seeds
                   COMMENT "Writing the snapshot fuzz target's seed snapshots")
add_custom_target(fuzz_snapshot_seeds ALL DEPENDS ${snapshot_seeds}/particles-1d.hdf5)

add_custom_target(fuzz_targets)
set(manifest "")
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(src ${PROJECT_SOURCE_DIR})

# hydro_fuzz_target(NAME DICT file [FLAGS flags...] [SEEDS folders...]
#                   [LIBRARY_CRASHES library GUARD target]): the libFuzzer executable fuzz_NAME
# from NAME_fuzz.cpp; its seed folders are SEEDS, corpus/NAME and regressions/NAME (those that
# exist when it runs); FLAGS are libFuzzer flags of fuzzing runs. With LIBRARY_CRASHES, a crash
# whose faulting frame is in that shared library is accepted when target GUARD survives the
# input (run_target.sh checks each); any other crash is a finding.
function(hydro_fuzz_target name)
  cmake_parse_arguments(ARG "" "DICT;LIBRARY_CRASHES;GUARD" "FLAGS;SEEDS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE hydro_verification)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets fuzz_${name})
  set(seeds ${ARG_SEEDS} ${here}/corpus/${name} ${here}/regressions/${name})
  list(JOIN seeds ":" seeds)
  list(JOIN ARG_FLAGS " " flags)
  # name, executable, dictionary, fuzzing flags, seed folders, library whose crashes are
  # accepted, guard target (one tab-separated line each).
  set(manifest "${manifest}${name}\t$<TARGET_FILE:fuzz_${name}>\t${ARG_DICT}\t${flags}\t${seeds}\t${ARG_LIBRARY_CRASHES}\t${ARG_GUARD}\n"
      PARENT_SCOPE)
  set(run ${here}/run_target.sh ${CMAKE_CURRENT_BINARY_DIR}/targets.tsv ${name})
  # Replays every seed and regression input (fast; a fixed finding must stay fixed).
  add_test(NAME fuzz_${name}_replay COMMAND ${run} replay)
  set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS unit)
  # A short fuzzing run from the seeds (not the growing work corpus: its length stays 25 s).
  add_test(NAME fuzz_${name} COMMAND ${run} 25 --fresh)
  # (A library target replays its findings and their guard afterwards: minutes at worst.)
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endfunction()

hydro_fuzz_target(case_file DICT ${here}/case_keys.dict
                  SEEDS ${src}/cases ${src}/verification/testdata)
hydro_fuzz_target(set DICT ${here}/case_keys.dict)
hydro_fuzz_target(snapshot DICT ${here}/snapshot.dict SEEDS ${snapshot_seeds})
# The same reader in this process, in fork mode (HDF5's own crashes end a fuzzing child, not
# the run): hundreds of inputs per second instead of fuzz_snapshot's twenty.
hydro_fuzz_target(snapshot_in_process DICT ${here}/snapshot.dict SEEDS ${snapshot_seeds}
                  FLAGS -fork=1 -ignore_crashes=1 LIBRARY_CRASHES libhdf5 GUARD snapshot)
hydro_fuzz_target(ascii_ic DICT ${here}/ascii_ic.dict)
hydro_fuzz_target(riemann DICT ${here}/riemann.dict)
add_dependencies(fuzz_targets fuzz_snapshot_seeds)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/targets.tsv CONTENT "${manifest}")
