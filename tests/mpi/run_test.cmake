# CTest script: `quadtune campaign` under mpirun on two ranks (campaign/campaign_mpi.h) gives
# the records of a single process, resumes after a partial last line, fails cleanly on bad
# input, with status 2 and one line from rank 0, and stops every rank on SIGTERM to one.
#   cmake -DMPIEXEC=... -DQUADTUNE=... -DWORK_DIR=... [-DSANITIZE=ON] -P run_test.cmake
# The records are compared as tests/test_campaign.cpp's canonical_records does: sorted, without
# wall_s and held_out's seconds, through CMake's own JSON parser (no Python on a fresh machine).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(launcher ${MPIEXEC})
if(SANITIZE)
  # Open MPI leaks its own state at MPI_Finalize, from components it has unloaded by then (the
  # reports show no frame of quadtune's, nor any name to suppress). Leak checking stays on for the
  # single-process runs here and in the GoogleTest suite; ASan's memory errors and UBSan stay on.
  set(launcher ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 ${MPIEXEC})
endif()
# Open MPI refuses to run as root and to start more ranks than cores unless told; --timeout makes
# mpirun itself end a hung job, ranks included.
execute_process(COMMAND ${MPIEXEC} --version OUTPUT_VARIABLE version ERROR_QUIET)
if(version MATCHES "Open MPI|OpenRTE")
  list(APPEND launcher --allow-run-as-root --oversubscribe --timeout 120)
endif()
set(mpirun ${launcher} -n 2 ${QUADTUNE})

# Test functions and one quadrotor problem, 18 cells of a few milliseconds to a second.
set(config ${WORK_DIR}/config.json)
file(WRITE ${config} [=[
{"optimizers": [{"name": "pso", "options": {"population": 6}},
                {"name": "random", "options": {"batch_size": 5}},
                {"name": "ga", "options": {"population": 6}}],
 "problems": ["sphere:3", "rastrigin:2", "loop:yaw"], "seeds": 2, "budget": 30, "seed": 7}
]=])
set(cells 18)

# Runs COMMAND..., expecting exit status EXPECT; its stdout and stderr go to OUT and ERR.
function(run_expecting expect out err)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr TIMEOUT 200)
  if(NOT status STREQUAL "${expect}")
    message(FATAL_ERROR "exit status ${status}, not ${expect}: ${ARGN}\n${stdout}\n${stderr}")
  endif()
  set(${out} "${stdout}" PARENT_SCOPE)
  set(${err} "${stderr}" PARENT_SCOPE)
endfunction()

# The records of a results file without their wall times, sorted.
function(canonical_records results out)
  # As a CMake list: records have no ';' and their brackets balance.
  file(STRINGS ${results} lines)
  list(LENGTH lines n)
  if(NOT n EQUAL cells)
    message(FATAL_ERROR "${results} has ${n} records, not ${cells}")
  endif()
  set(records "")
  foreach(line IN LISTS lines)
    string(JSON record REMOVE "${line}" wall_s)
    # and the optimizer's CPU time (cost.optimizer_cpu_s), which is a time as well.
    string(JSON record REMOVE "${record}" cost optimizer_cpu_s)
    # and, with lane sharing, the lanes' CPU and wait times (cost.lanes), there or not.
    string(JSON without_lanes ERROR_VARIABLE no_lanes REMOVE "${record}" cost lanes)
    if(NOT no_lanes)
      set(record "${without_lanes}")
    endif()
    # Quadrotor records: the held-out test of all 128 flights, less its wall time.
    string(JSON problem GET "${record}" problem)
    if(problem STREQUAL "loop:yaw")
      string(JSON flights GET "${record}" held_out flights)
      if(NOT flights EQUAL 128)
        message(FATAL_ERROR "a loop:yaw record without its held-out test: ${line}")
      endif()
      string(JSON record REMOVE "${record}" held_out seconds)
    endif()
    list(APPEND records "${record}")
  endforeach()
  list(SORT records)
  set(${out} "${records}" PARENT_SCOPE)
endfunction()

function(expect_same_records a b)
  canonical_records(${a} records_a)
  canonical_records(${b} records_b)
  if(NOT records_a STREQUAL records_b)
    message(FATAL_ERROR "${a} and ${b} hold different records")
  endif()
endfunction()

# Exactly one line of quadtune's on stderr (mpirun adds its own banner), containing WHAT.
function(expect_one_line stderr what)
  string(REGEX MATCHALL "(^|\n)quadtune:" lines "${stderr}")
  list(LENGTH lines n)
  if(NOT n EQUAL 1 OR NOT stderr MATCHES "${what}")
    message(FATAL_ERROR "expected one line with '${what}' on stderr, got:\n${stderr}")
  endif()
endfunction()

# A single process, then two ranks of two threads each: the same records.
run_expecting(0 out err ${QUADTUNE} campaign ${config} --out ${WORK_DIR}/single --quiet)
run_expecting(0 out err ${mpirun} campaign ${config} --out ${WORK_DIR}/mpi --jobs 2 --quiet)
if(NOT out MATCHES "campaign: ${cells} cells \\(0 already done, ${cells} run\\)")
  message(FATAL_ERROR "unexpected summary from two ranks: ${out}")
endif()
expect_same_records(${WORK_DIR}/single/results.jsonl ${WORK_DIR}/mpi/results.jsonl)

# Resume under mpirun: the first 3 records and a partial 4th, as a kill leaves them.
file(MAKE_DIRECTORY ${WORK_DIR}/resume)
file(COPY ${WORK_DIR}/mpi/campaign.json DESTINATION ${WORK_DIR}/resume)
file(STRINGS ${WORK_DIR}/mpi/results.jsonl lines)
list(SUBLIST lines 0 3 kept)
list(JOIN kept "\n" text)
file(WRITE ${WORK_DIR}/resume/results.jsonl "${text}\n{\"optimizer\":\"pso\",\"options\":{\"popul")
run_expecting(0 out err ${mpirun} campaign ${config} --out ${WORK_DIR}/resume --quiet)
if(NOT out MATCHES "\\(3 already done, 15 run\\)" OR NOT err MATCHES "discarding a partial last line")
  message(FATAL_ERROR "unexpected resume:\n${out}\n${err}")
endif()
expect_same_records(${WORK_DIR}/single/results.jsonl ${WORK_DIR}/resume/results.jsonl)

# Rank 0 refuses a different config in DIR: every rank exits with 2, and DIR is untouched.
file(READ ${config} config_text)
string(REPLACE "\"seed\": 7" "\"seed\": 8" other_text "${config_text}")
file(WRITE ${WORK_DIR}/other.json "${other_text}")
run_expecting(2 out err ${mpirun} campaign ${WORK_DIR}/other.json --out ${WORK_DIR}/mpi --quiet)
expect_one_line("${err}" "holds a different campaign")
expect_same_records(${WORK_DIR}/single/results.jsonl ${WORK_DIR}/mpi/results.jsonl)

# A config every rank rejects alike: one line, from rank 0.
file(WRITE ${WORK_DIR}/bad.json "{\"optimizers\": [{\"name\": \"simplex\"}], \"problems\": [\"step\"]}")
run_expecting(2 out err ${mpirun} campaign ${WORK_DIR}/bad.json --out ${WORK_DIR}/bad --quiet)
expect_one_line("${err}" "unknown optimizer 'simplex'")
if(EXISTS ${WORK_DIR}/bad)
  message(FATAL_ERROR "a rejected config created its --out directory")
endif()

# Only rank 1 rejects its config (as when the nodes see different files): still one line from
# rank 0, naming rank 1, and every rank exits with 2.
run_expecting(2 out err ${launcher} -n 1 ${QUADTUNE} campaign ${config} --out ${WORK_DIR}/mixed
              : -n 1 ${QUADTUNE} campaign ${WORK_DIR}/bad.json --out ${WORK_DIR}/mixed)
expect_one_line("${err}" "unknown optimizer 'simplex'.*\\(on MPI rank 1\\)")
# SIGTERM to rank 1 alone while both ranks run a long cell: rank 1 tells rank 0, every rank
# abandons its cell in flight and exits with 128 + 15, rank 0 says how to resume, and the file
# holds only complete records (the short cells').
file(WRITE ${WORK_DIR}/long.json [=[
{"optimizers": [{"name": "random", "options": {"batch_size": 5}}],
 "problems": ["sphere:2", "step"], "seeds": 2, "budget": 100000, "seed": 4}
]=])
# On rank 1, a background shell sends SIGTERM to the shell's pid, which exec makes quadtune's.
file(WRITE ${WORK_DIR}/term-rank-1.sh [=[
if [ "$OMPI_COMM_WORLD_RANK$PMI_RANK" = 1 ]
then
  (sleep 4
   kill -TERM $$) &
fi
exec "$@"
]=])
string(TIMESTAMP started "%s")
run_expecting(143 out err ${launcher} -n 2 sh ${WORK_DIR}/term-rank-1.sh
  ${QUADTUNE} campaign ${WORK_DIR}/long.json --out ${WORK_DIR}/signal --quiet)
string(TIMESTAMP ended "%s")
math(EXPR seconds "${ended} - ${started}")
if(seconds GREATER 30)
  message(FATAL_ERROR "the ranks took ${seconds} s to stop after SIGTERM")
endif()
if(NOT err MATCHES "stopped by SIGTERM: [0-2] of 4 cells.*to resume, run: quadtune campaign")
  message(FATAL_ERROR "no resume line after SIGTERM:\n${err}")
endif()
file(STRINGS ${WORK_DIR}/signal/results.jsonl lines)
foreach(line IN LISTS lines)
  string(JSON problem GET "${line}" problem)
  if(NOT problem STREQUAL "sphere:2")
    message(FATAL_ERROR "a cell in flight was recorded: ${line}")
  endif()
endforeach()
message(STATUS "two MPI ranks: the records of a single process, resumed, clean failures, SIGTERM")
