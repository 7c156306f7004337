hydro_library(hydro_verification ${CMAKE_CURRENT_SOURCE_DIR}
              LINK hydro_solver hydro_reference nlohmann_json::nlohmann_json toml11::toml11
                   CLI11::CLI11)
# The report's JavaScript, vendored from npm at build time (reports/vendor-js): Vega-Lite,
# inlined into report.html, and playwright-core for the browser test.
set(HYDRO_REPORT_VENDOR ${PROJECT_BINARY_DIR}/vendor)
add_custom_command(
  OUTPUT ${HYDRO_REPORT_VENDOR}/vega.min.js
         ${HYDRO_REPORT_VENDOR}/node_modules/playwright-core/package.json
  COMMAND ${PROJECT_SOURCE_DIR}/reports/vendor-js ${HYDRO_REPORT_VENDOR} --browser
  DEPENDS ${PROJECT_SOURCE_DIR}/reports/vendor-js
  COMMENT "Vendoring the report's JavaScript from npm")
add_custom_target(report_vendor ALL DEPENDS ${HYDRO_REPORT_VENDOR}/vega.min.js)
target_compile_definitions(hydro_verification PUBLIC
  HYDRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HYDRO_VERSION="${PROJECT_VERSION}"
  HYDRO_PYTHON="${HYDRO_PYTHON}" HYDRO_REPORT_VENDOR="${HYDRO_REPORT_VENDOR}")
if(HYDRO_MPI)
  target_link_libraries(hydro_verification PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hydro_verification PUBLIC HYDRO_MPI=1)
else()
  target_compile_definitions(hydro_verification PUBLIC HYDRO_MPI=0)
endif()

add_executable(hydro hydro_main.cpp)
target_link_libraries(hydro PRIVATE hydro_verification)

add_test(NAME hydro_kernels_json
         COMMAND ${CMAKE_COMMAND} -DHYDRO=$<TARGET_FILE:hydro>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_kernels_json.cmake)
set_tests_properties(hydro_kernels_json PROPERTIES LABELS unit)

add_executable(verify verify_main.cpp)
target_link_libraries(verify PRIVATE hydro_verification)

# `hydro riemann`: bad input is one line on stderr and exit status 2; Sod gives Toro's p*.
function(hydro_command_test name status)
  cmake_parse_arguments(ARG "" "STDOUT;STDERR" "ARGS" ${ARGN})
  list(JOIN ARG_ARGS "|" args)
  set(defs -DCOMMAND=$<TARGET_FILE:hydro>|${args} -DSTATUS=${status})
  if(ARG_STDOUT)
    list(APPEND defs "-DSTDOUT=${ARG_STDOUT}")
  endif()
  if(ARG_STDERR)
    list(APPEND defs "-DSTDERR=${ARG_STDERR}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P
                                ${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

# The text table: one aligned row per kernel and dimension; the cubic spline's C = 8/3 and
# Gamma = sqrt(3) in 1D (Dehnen & Aly 2012, table 1).
hydro_command_test(hydro_kernels_table 0 ARGS kernels
                   STDOUT "^kernel +dim +C +Gamma +norm_error +gamma_error +derivative_error\ncubic-spline +1 +2\\.666666667 +1\\.7320508 ")

set(one_line "^hydro: [^\n]+\n$")
set(sod --left 1,0,1 --right 0.125,0,0.1 --gamma 1.4)
hydro_command_test(hydro_riemann_sod_p_star 0 ARGS riemann ${sod}
                   STDOUT "\"p_star\": 0\\.30313[0-4]")
hydro_command_test(hydro_riemann_sod_sample 0 ARGS riemann ${sod} --x0 0.5 --t 0.25 --points 4
                   STDOUT "^# x rho u p e\n0\\.125 1 0 1 2\\.5\n0\\.375 [^\n]+\n0\\.625 [^\n]+\n0\\.875 [^\n]+\n$")
hydro_command_test(hydro_riemann_negative_density 2 ARGS riemann --left -1,0,1 --right 1,0,1
                   STDERR "${one_line}")
hydro_command_test(hydro_riemann_negative_pressure 2 ARGS riemann --left 1,0,1 --right 1,0,-0.1
                   STDERR "${one_line}")
hydro_command_test(hydro_riemann_malformed_number 2 ARGS riemann --left 1,0,1x --right 1,0,1
                   STDERR "${one_line}")
hydro_command_test(hydro_riemann_malformed_state 2 ARGS riemann --left 1,0 --right 1,0,1
                   STDERR "${one_line}")
hydro_command_test(hydro_riemann_time_not_positive 2
                   ARGS riemann ${sod} --x0 0.5 --t 0 --points 10 STDERR "${one_line}")
hydro_command_test(hydro_riemann_unknown_solver 2 ARGS riemann ${sod} --solver roe
                   STDERR "^hydro: unknown riemann solver 'roe' \\(known: exact, hllc, trrs, tsrs[^)]*\\)\n$")

# Every bad input of testdata/ through its program: the documented exit status and one line
# naming the file, line and key (tests/check_bad_inputs.py says how each is run).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_bad_inputs.py
                 --bin $<TARGET_FILE_DIR:verify> ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
set_tests_properties(bad_inputs PROPERTIES LABELS unit)
# Two processes on one folder, kill -9, SIGINT, SIGTERM and a full disk mid-sweep lose nothing.
add_test(NAME verify_disturbed
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_interruptions.py
                 $<TARGET_FILE:verify>)
set_tests_properties(verify_disturbed PROPERTIES LABELS unit)
# Outside codes as methods: codes/hydro.toml's runs equal the built-in sph runs to the last
# bit; failing codes and bad descriptions end as documented.
add_test(NAME external_codes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_external.py
                 $<TARGET_FILE:verify>)
set_tests_properties(external_codes PROPERTIES LABELS verification)

# The reports of a family (reports/make_report.py): figures on disk and inline, expectations
# and the family page as results.json has them; the live progress bar in a terminal.
add_test(NAME verify_report
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_report.py
                 $<TARGET_FILE:verify>)
set_tests_properties(verify_report PROPERTIES LABELS verification)
# The reports in headless Chromium (Debian's, ci/bootstrap; driven by the vendored
# playwright-core): no console error or network request, every figure drawn, tooltips name
# their run, tables sort, nothing wider than a 1366 x 768 screen.
find_program(HYDRO_CHROMIUM NAMES chromium chromium-browser)
find_program(HYDRO_NODE NAMES node nodejs)
add_test(NAME report_browser
         COMMAND ${HYDRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_browser_reports.py
                 $<TARGET_FILE:verify> ${HYDRO_REPORT_VENDOR} ${HYDRO_CHROMIUM} ${HYDRO_NODE})
set_tests_properties(report_browser PROPERTIES LABELS report TIMEOUT 600)
# make_report.py's data handling on its own (Pareto fronts, cost at equal error, colours,
# the dashboard's order).
add_test(NAME report_unit COMMAND ${HYDRO_PYTHON} ${PROJECT_SOURCE_DIR}/reports/make_report_test.py)
set_tests_properties(report_unit PROPERTIES LABELS unit)

# `mpirun -n 1/2/3 verify` equals `verify --jobs 1` but for cost; resumes across MPI and not;
# a killed run or a stopped worker rank costs one run (tests/check_mpi.py).
if(HYDRO_MPI)
  add_test(NAME verify_mpi
           COMMAND ${HYDRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_mpi.py
                   $<TARGET_FILE:verify>)
  math(EXPR mpi_timeout "900 * ${HYDRO_TEST_TIMEOUT_FACTOR}")
  set_tests_properties(verify_mpi PROPERTIES LABELS mpi TIMEOUT ${mpi_timeout} ENVIRONMENT
                       HYDRO_TEST_TIMEOUT_FACTOR=${HYDRO_TEST_TIMEOUT_FACTOR})
endif()

# The mutation check (ci/mutants: every verification/mutants/*.patch must be killed). Two to
# three hours on 2 cores: label mutants, which ci/test leaves out (ctest -L mutants, ci/mutants).
add_test(NAME mutants COMMAND ${PROJECT_SOURCE_DIR}/ci/mutants)
set_tests_properties(mutants PROPERTIES LABELS mutants TIMEOUT 21600)

# The docs copy the case table, the names and the key table from the programs: current?
add_test(NAME docs_current
         COMMAND ${PROJECT_SOURCE_DIR}/ci/update-docs --check $<TARGET_FILE:verify>)
set_tests_properties(docs_current PROPERTIES LABELS unit)

# Bit-identity of final states: every run of the two sweeps below against the hashes in
# tests/state_hashes.txt (a change of structure must not change them; after a deliberate
# change of results, ci/record-state-hashes rewrites the file).
foreach(spec "sod|--kernels;all" "sod-2d-particles|")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 case)
  list(SUBLIST parts 1 -1 args)
  add_test(NAME verify_state_hashes_${case}
           COMMAND ${CMAKE_COMMAND} -DVERIFY=$<TARGET_FILE:verify> -DCASE=${case} "-DARGS=${args}"
                   -DOUT=${PROJECT_BINARY_DIR}/verify-hashes
                   -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/tests/state_hashes.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_state_hashes.cmake)
  set_tests_properties(verify_state_hashes_${case} PROPERTIES LABELS verification
                       ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# Every case end to end: its [quick] sweep in the default run (label verification), and its
# full sweep (label full: about a minute or less on 2 cores, so ci/test runs them too; label
# long for the full sweeps that take minutes, which ci/test leaves out: their quick sweeps
# check the same bounds).
# On 2 cores: gresho-particles 3 min (350 CPU s), sedov-3d 5, noh-3d 5 (480), sod-3d 4 (340).
set(long_full_sweeps gresho-particles sedov-3d noh-3d sod-3d)
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
foreach(case_file ${case_files})
  get_filename_component(case ${case_file} NAME_WE)
  add_test(NAME verify_quick_${case}
           COMMAND verify --case ${case_file} --quick --no-report --fresh --jobs 1
                   --out ${PROJECT_BINARY_DIR}/verify-quick)
  # ctest -j runs two of these at once, each run with OpenMP threads on every core: spinning
  # waiters would then fill cpu_s (6x measured under load); passive waiting keeps it honest.
  set_tests_properties(verify_quick_${case} PROPERTIES LABELS verification
                       ENVIRONMENT OMP_WAIT_POLICY=passive)
  add_test(NAME verify_full_${case}
           COMMAND verify --case ${case_file} --no-report --fresh --out ${PROJECT_BINARY_DIR}/verify-full)
  set(full_label full)
  if(case IN_LIST long_full_sweeps)
    set(full_label long)
  endif()
  set_tests_properties(verify_full_${case} PROPERTIES LABELS ${full_label} RUN_SERIAL TRUE)
endforeach()

# libFuzzer targets of the case loader, --set, the snapshot and ASCII IC readers and hydro riemann.
if(HYDRO_FUZZ)
  add_subdirectory(fuzz)
endif()
