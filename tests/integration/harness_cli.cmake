# formation-harness's exit statuses: 0 for a good run, 2 for bad input and for results
# that would be overwritten without --force.
# Arguments: -DHARNESS=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(expect_exit expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL ${expected})
    message(FATAL_ERROR "expected exit ${expected}, got ${code} from: ${ARGN}\n${out}\n${err}")
  endif()
  set(last_stderr "${err}" PARENT_SCOPE)
endfunction()

expect_exit(0 "${HARNESS}" --help)
expect_exit(0 "${HARNESS}" run --help)

# A scenario whose goal lies in a wall: bad input, the message names the key.
file(WRITE "${WORK_DIR}/bad.yaml"
  "map: {yaml: ${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml}\n"
  "formation: ${SOURCE_DIR}/plugin/config/triangle.yaml\n"
  "start: {x_m: 0, y_m: 0}\ngoal: [12, 1.5]\n")
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/bad.yaml" --out "${WORK_DIR}/bad")
if(NOT last_stderr MATCHES "goal: lies inside a wall")
  message(FATAL_ERROR "message does not name the goal: ${last_stderr}")
endif()
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/missing.yaml" --out "${WORK_DIR}/bad")

# A short good run exits 0; running again into the same directory needs --force.
file(WRITE "${WORK_DIR}/short.yaml"
  "map: {yaml: ${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml}\n"
  "formation: ${SOURCE_DIR}/plugin/config/triangle.yaml\n"
  "start: {x_m: 0, y_m: 0}\ngoal: [3, 0]\nduration_s: 30\n")
expect_exit(0 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/run")
foreach(output trajectory.csv metrics.json report.md report.html map.png follower_speed.png speeds.png clearance.png)
  if(NOT EXISTS "${WORK_DIR}/run/${output}")
    message(FATAL_ERROR "${output} was not written")
  endif()
endforeach()
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/run")
expect_exit(0 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/run" --force)

# Quick mode: a map, a start and a goal; bad values are bad input.
expect_exit(0 "${HARNESS}" run --map "${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml" --start 0,0,0 --goal 3,0
            --formation wedge --robots 3 --spacing 1.2 --out "${WORK_DIR}/quick")
expect_exit(2 "${HARNESS}" run --map "${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml" --start 0,0 --goal 3,0
            --out "${WORK_DIR}/quick2")
if(NOT last_stderr MATCHES "--start")
  message(FATAL_ERROR "message does not name --start: ${last_stderr}")
endif()
expect_exit(2 "${HARNESS}" run --map "${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml" --start 0,1.9,0 --goal 3,0
            --out "${WORK_DIR}/quick3")

# The overrides: a control period shorter than the physics step is bad input.
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/over" --physics-step-ms 50
            --control-period-ms 20)
expect_exit(0 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/fast" --physics-step-ms 100
            --control-period-ms 100 --no-verify --no-report)

# verify re-checks the recording: 0 when collision-free, 2 without a recording.
expect_exit(0 "${HARNESS}" verify "${WORK_DIR}/run")
expect_exit(2 "${HARNESS}" verify "${WORK_DIR}/nothing-here")
# verify --exhaustive makes the run again with every FCL query at every step: 0 when its
# verdict and minima agree with the recorded ones; 2 when the scenario and seed no longer
# give the recorded trajectory (here: a run made with a command-line override).
expect_exit(0 "${HARNESS}" verify "${WORK_DIR}/run" --exhaustive)
expect_exit(0 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/dropped" --scan-drop 0.3 --no-report)
expect_exit(2 "${HARNESS}" verify "${WORK_DIR}/dropped" --exhaustive)
if(NOT last_stderr MATCHES "another trajectory")
  message(FATAL_ERROR "verify --exhaustive does not say the run cannot be made again: ${last_stderr}")
endif()

# sweep: a short sweep writes its summary, plots and one row per seed, exits 0 without
# collisions, and refuses bad fault options and an existing summary.
expect_exit(0 "${HARNESS}" sweep --help)
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 3 --jobs 2 --out "${WORK_DIR}/sweep" --scan-drop 0.1)
foreach(output summary.json summary.md runs.csv outcomes.png min_clearance.png time_to_goal.png)
  if(NOT EXISTS "${WORK_DIR}/sweep/${output}")
    message(FATAL_ERROR "sweep: ${output} was not written")
  endif()
endforeach()
file(READ "${WORK_DIR}/sweep/summary.json" summary)
string(JSON runs GET "${summary}" runs)
string(JSON drop GET "${summary}" faults scan_drop)
if(NOT runs EQUAL 3 OR NOT drop EQUAL 0.1)
  message(FATAL_ERROR "sweep summary: runs ${runs}, scan_drop ${drop}")
endif()
expect_exit(2 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 3 --out "${WORK_DIR}/sweep")
expect_exit(2 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 3 --out "${WORK_DIR}/sweep2" --blackout ghost,1,2)
if(NOT last_stderr MATCHES "--blackout: 'ghost' is not a robot")
  message(FATAL_ERROR "message does not name the option: ${last_stderr}")
endif()
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/run3" --motor-failure left)
# Timing faults on the command line go into the sweep's fault levels; bad ones are refused.
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 2 --out "${WORK_DIR}/timed" --cycle-delay-ms 50
            --cycle-jitter-ms 20 --missed-cycles 0.1 --bunched-scans 0.2)
file(READ "${WORK_DIR}/timed/summary.json" timed)
string(JSON delay GET "${timed}" faults timing delay_ms)
string(JSON bunched GET "${timed}" faults timing bunched_scans)
if(NOT delay EQUAL 50 OR NOT bunched EQUAL 0.2)
  message(FATAL_ERROR "sweep summary's timing faults: delay ${delay}, bunched ${bunched}")
endif()
expect_exit(2 "${HARNESS}" run "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/run4" --missed-cycles 2)

# sweep --check-only checks the scenario and options and writes nothing.
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 3 --out "${WORK_DIR}/checked" --check-only)
if(EXISTS "${WORK_DIR}/checked")
  message(FATAL_ERROR "sweep --check-only wrote ${WORK_DIR}/checked")
endif()
expect_exit(2 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 3 --out "${WORK_DIR}/checked" --check-only
            --blackout ghost,1,2)

# merge: two shards of 4 seeds equal one sweep of 8, per seed (runs.csv byte for byte) and
# in every count; shards that overlap, leave a gap or differ in faults are refused.
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 8 --jobs 2 --out "${WORK_DIR}/whole" --scan-drop 0.2)
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 4 --jobs 1 --out "${WORK_DIR}/shard0" --scan-drop 0.2)
expect_exit(0 "${HARNESS}" sweep "${WORK_DIR}/short.yaml" --seeds 4 --first-seed 5 --jobs 1 --out "${WORK_DIR}/shard1"
            --scan-drop 0.2)
expect_exit(0 "${HARNESS}" merge "${WORK_DIR}/shard1" "${WORK_DIR}/shard0" --out "${WORK_DIR}/merged")
file(READ "${WORK_DIR}/whole/runs.csv" whole_rows)
file(READ "${WORK_DIR}/merged/runs.csv" merged_rows)
if(NOT whole_rows STREQUAL merged_rows)
  message(FATAL_ERROR "merged runs.csv differs from one sweep's:\n${merged_rows}\nvs\n${whole_rows}")
endif()
file(READ "${WORK_DIR}/whole/summary.json" whole_summary)
file(READ "${WORK_DIR}/merged/summary.json" merged_summary)
foreach(key runs successes graceful_stops timeouts collisions success_rate first_seed last_seed failed_runs faults
        scenario_file inputs_fingerprint build_fingerprint replay)
  string(JSON a GET "${whole_summary}" ${key})
  string(JSON b GET "${merged_summary}" ${key})
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "merged summary.json's ${key} is ${b}, one sweep's ${a}")
  endif()
endforeach()
expect_exit(2 "${HARNESS}" merge "${WORK_DIR}/shard0" "${WORK_DIR}/whole" --out "${WORK_DIR}/merged2")
if(NOT last_stderr MATCHES "overlap shard")
  message(FATAL_ERROR "merge does not name the overlap: ${last_stderr}")
endif()
expect_exit(2 "${HARNESS}" merge "${WORK_DIR}/shard0" "${WORK_DIR}/sweep" --out "${WORK_DIR}/merged2")
if(NOT last_stderr MATCHES "faults")
  message(FATAL_ERROR "merge does not name the differing faults: ${last_stderr}")
endif()
expect_exit(2 "${HARNESS}" merge "${WORK_DIR}/shard1" --out "${WORK_DIR}/merged")

# reproduce (the budget is a minute, so the exit status never depends on the machine's speed):
# a scenario without observations is bad input; a run whose observations do not
# all hold exits 1 and still writes its folder and the summary; one whose do, 0.
expect_exit(2 "${HARNESS}" reproduce "${WORK_DIR}/short.yaml" --out "${WORK_DIR}/paper")
if(NOT last_stderr MATCHES "observations: missing")
  message(FATAL_ERROR "message does not name the observations block: ${last_stderr}")
endif()
file(WRITE "${WORK_DIR}/observed.yaml"
  "map: {yaml: ${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml}\n"
  "formation: ${SOURCE_DIR}/plugin/config/triangle.yaml\n"
  "start: {x_m: 0, y_m: 0}\ngoal: [3, 0]\nduration_s: 30\n"
  "observations: {control_budget_ms: 60000}\n")
file(WRITE "${WORK_DIR}/unmet.yaml"
  "map: {yaml: ${SOURCE_DIR}/maps/demo/narrowing_corridor.yaml}\n"
  "formation: ${SOURCE_DIR}/plugin/config/triangle.yaml\n"
  "name: unmet\nstart: {x_m: 0, y_m: 0}\ngoal: [3, 0]\nduration_s: 1\n"
  "observations: {control_budget_ms: 60000}\n")
expect_exit(0 "${HARNESS}" reproduce "${WORK_DIR}/observed.yaml" --out "${WORK_DIR}/paper" --no-report)
expect_exit(1 "${HARNESS}" reproduce "${WORK_DIR}/observed.yaml" "${WORK_DIR}/unmet.yaml" --out "${WORK_DIR}/paper2"
            --no-report)
foreach(output summary.md summary.json observed/observations.json unmet/metrics.json unmet/trajectory.csv)
  if(NOT EXISTS "${WORK_DIR}/paper2/${output}")
    message(FATAL_ERROR "reproduce did not write ${output}")
  endif()
endforeach()
file(READ "${WORK_DIR}/paper2/summary.json" summary)
string(JSON all_hold GET "${summary}" all_hold)
string(JSON second GET "${summary}" experiments 1 experiment)
if(all_hold OR NOT second STREQUAL "unmet")
  message(FATAL_ERROR "summary.json: all_hold ${all_hold}, second experiment '${second}'")
endif()
expect_exit(2 "${HARNESS}" reproduce "${WORK_DIR}/observed.yaml" --out "${WORK_DIR}/paper" --no-report)
# Two scenarios of one name would share a folder: bad input.
expect_exit(2 "${HARNESS}" reproduce "${WORK_DIR}/observed.yaml" "${WORK_DIR}/observed.yaml" --out "${WORK_DIR}/paper3")
if(NOT last_stderr MATCHES "name: 'observed' is also")
  message(FATAL_ERROR "message does not name the shared name: ${last_stderr}")
endif()
