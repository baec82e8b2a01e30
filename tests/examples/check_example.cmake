# SPDX-License-Identifier: MIT
# Runs an example program and checks its exit code and outputs (cmake -P script).
#   -DEXE=<program> -DOUT=<folder> -DMODE=smoke|bad_flag|restart -DARGS=<;-list of arguments>
#   smoke: runs ARGS without --quiet; stdout must be the banner ("<program>: <n> particles
#   (<m> fluid), [<p> processes, ]dx = ..., output in OUT...") first and "<program>: wrote
#   summary.json ... in OUT..." last.
#   bad_flag: exit code 2, one line on stderr (matching the regex EXPECT if given), no OUT.
#   restart: runs ARGS with --checkpoint-every, resumes from the first checkpoint in a second
#   folder, and requires both summaries to carry the same state_hash and steps (the total),
#   the resumed one fewer steps_this_run; both are --quiet: nothing on stdout.
#   same_state: runs ARGS as LAUNCH and as LAUNCH_B say (--quiet) and requires the same
#   state_hash and steps, and the same contents of each file of SAME_FILES under OUT: a
#   distributed run on two process counts.
#   -DKEYS=<;-list of summary.json keys that must be present> -DFILES=<;-list of files under OUT>
#   -DLAUNCH=<;-list> runs the program under it (e.g. mpirun;-np;2); -DRESUME_LAUNCH the
#   resumed run of restart (default LAUNCH).
file(REMOVE_RECURSE "${OUT}")
if(NOT DEFINED RESUME_LAUNCH)
  set(RESUME_LAUNCH ${LAUNCH})
endif()
if(MODE STREQUAL "same_state")
  foreach(run IN ITEMS a b)
    if(run STREQUAL "a")
      set(launch ${LAUNCH})
    else()
      set(launch ${LAUNCH_B})
    endif()
    execute_process(COMMAND ${launch} "${EXE}" ${ARGS} --out "${OUT}/${run}" --quiet
                    RESULT_VARIABLE code ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
      message(FATAL_ERROR "run '${launch}' failed with ${code}: ${err}")
    endif()
    file(READ "${OUT}/${run}/summary.json" summary)
    string(JSON hash_${run} GET "${summary}" state_hash)
    string(JSON steps_${run} GET "${summary}" steps)
  endforeach()
  if(NOT hash_a STREQUAL hash_b OR NOT steps_a EQUAL steps_b)
    message(FATAL_ERROR "'${LAUNCH}' ended in ${hash_a} after ${steps_a} steps, '${LAUNCH_B}' in "
      "${hash_b} after ${steps_b}")
  endif()
  foreach(name IN LISTS SAME_FILES)
    file(READ "${OUT}/a/${name}" text_a)
    file(READ "${OUT}/b/${name}" text_b)
    if(NOT text_a STREQUAL text_b)
      message(FATAL_ERROR "${name} differs between '${LAUNCH}' and '${LAUNCH_B}' (${OUT}/a, ${OUT}/b)")
    endif()
  endforeach()
  message(STATUS "'${LAUNCH}' and '${LAUNCH_B}': state_hash ${hash_a} after ${steps_a} steps; "
    "the same ${SAME_FILES}")
  return()
endif()
get_filename_component(program "${EXE}" NAME)
if(MODE STREQUAL "bad_flag")
  execute_process(COMMAND "${EXE}" ${ARGS} --out "${OUT}" RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "expected exit code 2 for '${ARGS}', got ${code}: ${err}")
  endif()
  string(FIND "${err}" "\n" newline)
  if(NOT newline EQUAL -1 OR err STREQUAL "")
    message(FATAL_ERROR "expected one line on stderr for '${ARGS}', got: ${err}")
  endif()
  if(DEFINED EXPECT AND NOT err MATCHES "${EXPECT}")
    message(FATAL_ERROR "the message for '${ARGS}' does not match '${EXPECT}': ${err}")
  endif()
  if(EXISTS "${OUT}")
    message(FATAL_ERROR "a rejected command line created the output folder ${OUT}")
  endif()
  message(STATUS "rejected as expected: ${err}")
  return()
endif()
if(MODE STREQUAL "restart")
  execute_process(COMMAND ${LAUNCH} "${EXE}" ${ARGS} --checkpoint-every ${CHECKPOINT_EVERY} --out "${OUT}/full"
                  --quiet RESULT_VARIABLE code OUTPUT_VARIABLE out_full ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "uninterrupted run failed with ${code}: ${err}")
  endif()
  file(GLOB checkpoints "${OUT}/full/checkpoints/checkpoint_*.silt")
  list(SORT checkpoints)
  list(LENGTH checkpoints count)
  if(count LESS 2)
    message(FATAL_ERROR "expected at least 2 checkpoints, found ${count}")
  endif()
  list(GET checkpoints 0 first)
  execute_process(COMMAND ${RESUME_LAUNCH} "${EXE}" ${ARGS} --restart "${first}" --out "${OUT}/resumed" --quiet
                  RESULT_VARIABLE code OUTPUT_VARIABLE out_resumed ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "resumed run failed with ${code}: ${err}")
  endif()
  if(NOT "${out_full}${out_resumed}" STREQUAL "")
    message(FATAL_ERROR "--quiet runs printed on stdout: ${out_full}${out_resumed}")
  endif()
  file(READ "${OUT}/full/summary.json" full)
  file(READ "${OUT}/resumed/summary.json" resumed)
  foreach(key IN ITEMS state_hash steps steps_this_run)
    string(JSON ${key}_full GET "${full}" ${key})
    string(JSON ${key}_resumed GET "${resumed}" ${key})
  endforeach()
  if(NOT state_hash_full STREQUAL state_hash_resumed)
    message(FATAL_ERROR
      "resumed run ended in state ${state_hash_resumed}, uninterrupted in ${state_hash_full}")
  endif()
  if(NOT steps_resumed EQUAL steps_full OR NOT steps_this_run_full EQUAL steps_full OR
     NOT steps_this_run_resumed LESS steps_full)
    message(FATAL_ERROR "steps (the total) / steps_this_run: uninterrupted ${steps_full} / "
      "${steps_this_run_full}, resumed ${steps_resumed} / ${steps_this_run_resumed}")
  endif()
  message(STATUS "resumed from ${first}: state_hash ${state_hash_full} and ${steps_full} steps in "
    "both runs, ${steps_this_run_resumed} of them in the resumed one")
  return()
endif()
execute_process(COMMAND ${LAUNCH} "${EXE}" ${ARGS} --out "${OUT}" RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${EXE} failed with ${code}: ${err}")
endif()
# stdout: the banner first, the line naming what was written last.
string(STRIP "${out}" out)
string(REPLACE "\n" ";" lines "${out}")
list(GET lines 0 banner)
list(GET lines -1 done)
string(FIND "${banner}" ", output in ${OUT}" banner_out)
if(NOT banner MATCHES "^${program}: [0-9]+ particles \\([0-9]+ fluid\\), ([0-9]+ processes, )?dx = [0-9.e+-]+ m, [0-9]+ threads?, to t = [0-9.e+-]+ s, output in "
   OR banner_out EQUAL -1)
  message(FATAL_ERROR "stdout does not start with the banner: ${out}")
endif()
string(FIND "${done}" " in ${OUT}" done_out)
if(NOT done MATCHES "^${program}: wrote summary.json" OR done_out EQUAL -1)
  message(FATAL_ERROR "stdout does not end with the outputs line: ${out}")
endif()
if(KEYS)
  file(READ "${OUT}/summary.json" summary)
endif()
foreach(key IN LISTS KEYS)
  string(JSON value ERROR_VARIABLE missing GET "${summary}" "${key}")
  if(missing)
    message(FATAL_ERROR "summary.json lacks '${key}': ${summary}")
  endif()
endforeach()
foreach(f IN LISTS FILES)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "missing output ${OUT}/${f}")
  endif()
endforeach()
