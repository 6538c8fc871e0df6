# Command-line tests: bad input gives one line naming file:line:col and key, the
# documented exit code, and no output file; good runs give the figures the paper reports.
set(RNSIM $<TARGET_FILE:rnsim_cli>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(CASES ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(PLANS ${PROJECT_SOURCE_DIR}/models/plans)

function(cli_case name code regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} ${regex} -- ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
function(bad_plan name code regex)
  cli_case(${name} ${code} ${regex} ${RNSIM} ${CASES}/${name}.yaml -o out.csv --report-json out.json)
endfunction()

# exit 3: invalid input
cli_case(missing_file 3 "nowhere.yaml: cannot open plan file" ${RNSIM} nowhere.yaml -o out.csv)
bad_plan(bad_syntax 3 "bad_syntax.yaml:4:1: YAML syntax error")
bad_plan(unknown_key 3 "unknown_key.yaml:10:5: phases\\[0\\]\\.kpp: unknown key 'kpp'")
bad_plan(wrong_type 3 "wrong_type.yaml:8:15: phases\\[0\\]\\.duration: expected a number, got 'five'")
bad_plan(missing_key 3 "missing_key.yaml:7:5: phases\\[0\\]: missing required key 'duration'")
bad_plan(duration_negative 3 "duration_negative.yaml:8:15: phases\\[0\\]\\.duration: must be > 0, got '-5'")
bad_plan(duration_zero 3 "duration_zero.yaml:8:15: phases\\[0\\]\\.duration: must be > 0, got '0'")
bad_plan(nan_value 3 "nan_value.yaml:10:9: phases\\[0\\]\\.kp: expected a finite number, got '\\.nan'")
bad_plan(inf_value 3 "inf_value.yaml:10:17: phases\\[0\\]\\.goal\\.ee\\[0\\]: expected a finite number, got '\\.inf'")
bad_plan(unknown_controller 3 "unknown_controller.yaml:9:17: phases\\[0\\]\\.controller: unknown value 'split_pt'")
bad_plan(unknown_link 3 "unknown_link.yaml:3:24: model\\.end_effector\\.link: .*end-effector link 'gripper' does not exist")
bad_plan(urdf_missing 3 "urdf_missing.yaml:2:9: model\\.urdf: URDF file '.*no_such_robot\\.urdf' does not exist")
# a URDF that leaves the plane makes the plan spatial (hold works in both backends); a
# spatial-only controller on a planar robot names the backends
cli_case(urdf_nonplanar 0 "^hold +hold +0-1 +0 " ${RNSIM} ${CASES}/urdf_nonplanar.yaml --no-csv)
bad_plan(planar_joint_pd 3 "planar_joint_pd.yaml:8:.*phases\\[0\\]\\.controller: 'joint_pd' is a spatial controller and this robot is planar")
bad_plan(urdf_nonplanar_forced 3 "urdf_nonplanar_forced.yaml:2:9: model\\.urdf: .*nonplanar\\.urdf: joint 'joint2': axis \\(0 1 0\\) is not \\+-z")
bad_plan(target_unreachable 3 "target_unreachable.yaml:10:16: phases\\[0\\]\\.goal\\.ee: .*beyond the arm's reach")
bad_plan(singular_start 3 "singular_start.yaml:4:15: initial\\.joints_deg: the start posture is singular")
bad_plan(rtol_nonpositive 3 "rtol_nonpositive.yaml:6:20: integrator\\.rtol: must be > 0, got '0'")
bad_plan(nonlinear_solver_unknown 3 "nonlinear_solver_unknown.yaml:6:47: integrator\\.nonlinear_solver: unknown value 'newtons'")
bad_plan(torque_kinematic 3 "torque_kinematic.yaml:7:.*controller: 'torque' .*needs simulation\\.mode: dynamic")
bad_plan(wrong_length 3 "wrong_length.yaml:4:15: initial\\.joints_deg: expected 3 numbers, got 2")
cli_case(model_nonplanar 3 "nonplanar\\.urdf: joint 'joint2': axis" ${RNSIM} model --backend planar ${CASES}/nonplanar.urdf)
# spatial plans (docs/spatial.md)
bad_plan(sp_unknown_key 3 "sp_unknown_key.yaml:9:5: phases\\[0\\]\\.kdd: unknown key 'kdd' \\(did you mean 'kd'")
bad_plan(sp_wrong_length 3 "sp_wrong_length.yaml:4:60: phases\\[0\\]\\.torques: expected 7 numbers, got 3")
bad_plan(sp_nan_gain 3 "sp_nan_gain.yaml:4:97: phases\\[0\\]\\.kp: expected a finite number, got '\\.nan'")
bad_plan(sp_bad_wheel 3 "sp_bad_wheel.yaml:4:25: model\\.wheels\\[0\\]\\.axis: must be a nonzero vector")
bad_plan(sp_missing_wheels 3 "sp_missing_wheels.yaml:1:.*model\\.wheels: .*no_such_wheels\\.yaml: cannot open wheels file")
bad_plan(sp_bad_payload 3 "sp_bad_payload.yaml:8:47: phases\\[0\\]\\.payload\\.inertia: .*triangle inequality")
bad_plan(sp_unknown_frame 3 "sp_unknown_frame.yaml:4:.*payload\\.frame: model 'sat7': no frame named 'gripper' \\(frames: tool\\)")
cli_case(sp_hold 0 "^still +hold +0-5 +0 " ${RNSIM} ${CASES}/sp_hold.yaml --no-csv)
bad_plan(sp_rw_no_wheels 3 "sp_rw_no_wheels.yaml:4:43: phases\\[0\\]\\.controller: rw_attitude needs reaction wheels whose axes span 3-D space .*0 wheels")
bad_plan(sp_rate_full 3 "sp_rate_full.yaml:5:.*phases\\[0\\]\\.controller: the rate law 'far_transpose' runs in the reduced formulation only")
bad_plan(sp_kinematic_torque 3 "sp_kinematic_torque.yaml:5:.*phases\\[0\\]\\.controller: 'torque' is torque-driven: it needs simulation.mode: dynamic")
bad_plan(sp_goal_2d 3 "sp_goal_2d.yaml:4:.*phases\\[0\\]\\.goal\\.ee: a spatial robot's end-effector goal has 3 coordinates")
cli_case(sp_auto_attitude 0 "note: phase 'ptp': attitude_joints auto: \\[joint1, joint2, joint4\\] \\(condition [0-9.e-]+ at the start posture\\)" ${RNSIM} ${CASES}/sp_auto_attitude.yaml --no-csv)
cli_case(sp_auto_attitude_check 0 "note: phase 'ptp': attitude_joints auto: \\[joint1, joint2, joint4\\]" ${RNSIM} check ${CASES}/sp_auto_attitude.yaml)
bad_plan(sp_auto_attitude_later 3 "sp_auto_attitude_later.yaml:7:.*phases\\[1\\]\\.attitude_joints: auto needs the phase's start posture, known here for the first phase only")
bad_plan(sp_beyond_reach 3 "sp_beyond_reach.yaml:5:.*phases\\[0\\]\\.goal\\.ee: target \\[0\\.5, 0\\.5, 2\\.4\\] m of \\{A\\} is 2\\.50[0-9]* m from joint 1, beyond the arm's reach of 2\\.297 m")
bad_plan(sp_singular_attitude 3 "sp_singular_attitude.yaml:7:70: phases\\[0\\]\\.attitude_joints: the attitude joints' block of H~_wm is singular at the start posture .*best-conditioned joints there are \\[joint1, joint2, joint4\\]")
bad_plan(sp_rank_deficient 3 "sp_rank_deficient.yaml:6:5: phases\\[0\\]: H~_wm has rank < 3 at the start posture")
bad_plan(sp_posture_size 3 "sp_posture_size.yaml:.*phases\\[0\\]\\.posture_deg: expected 7 numbers")
bad_plan(sp_pose_rns 3 "sp_pose_rns.yaml:9:11: phases\\[0\\]\\.goal: a pose goal .* dimension n - 3 = 4 \\(7 joints\\): eq\\. \\(4\\) cannot track it")
bad_plan(sp_pose_both 3 "sp_pose_both.yaml:9:.*goal\\.quaternion: give orientation_rpy_deg or quaternion, not both")
bad_plan(sp_pose_quat 3 "sp_pose_quat.yaml:9:.*goal\\.quaternion: must be a unit quaternion")
bad_plan(sp_kw_position 3 "sp_kw_position.yaml:9:9: phases\\[0\\]\\.kw: kw is the orientation gain of a goal with an orientation")
bad_plan(sp_dup_phase 3 "sp_dup_phase.yaml:5:12: phases\\[1\\]\\.name: duplicate phase name 'a'")
bad_plan(sp_huge_output 3 "sp_huge_output.yaml:3:25: simulation\\.output_dt: the trajectory CSV would be about")
cli_case(mode_torque 3 "torque_dynamic.yaml: phase 'push': controller 'torque' is torque-driven: it needs --mode dynamic" ${RNSIM} ${CASES}/torque_dynamic.yaml --mode kinematic -o out.csv)
cli_case(sp_mode_full 3 "sp_full_torque.yaml: simulation\\.formulation: full: --mode kinematic needs the reduced formulation" ${RNSIM} ${CASES}/sp_full_torque.yaml --mode kinematic -o out.csv)
cli_case(sp_mode_torque 3 "sat7_slew.yaml: phase 'slew': controller 'joint_pd' is torque-driven: it needs --mode dynamic" ${RNSIM} ${PLANS}/sat7_slew.yaml --mode kinematic -o out.csv)
cli_case(model_sat7 0 "every joint at 0\\.5 rad .*: dimension 4 \\(n = 7, rank H~_wm = 3\\)" ${RNSIM} model ${PROJECT_SOURCE_DIR}/models/sat7.urdf)
cli_case(model_ets_vii 0 "robot 'ets_vii' \\(spatial\\): 7 bodies, 6 moving joints" ${RNSIM} model ${PROJECT_SOURCE_DIR}/models/ets_vii.urdf)
cli_case(check_sat7 0 "ok: plan 'sat7_slew', spatial robot 'sat7' \\(7 joints, 4 wheels\\), 3 phases, 50 s" ${RNSIM} check ${PLANS}/sat7_slew.yaml)
add_test(NAME cli.spatial_run COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_spatial.py ${RNSIM} ${PLANS}/sat7_slew.yaml)
add_test(NAME cli.capture3d COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${PLANS}/capture3d.yaml joint_pd_quintic rw_attitude rns_pinv split_ptp)
add_test(NAME cli.capture3d_kinematic COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${PLANS}/capture3d.yaml --kinematic joint_pd_quintic rw_attitude rns_pinv split_ptp)
add_test(NAME cli.ets7_zero_reaction_kinematic COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${PLANS}/ets7_zero_reaction.yaml --kinematic rns_pinv rns_pinv)
add_test(NAME cli.ets7_zero_reaction COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${PLANS}/ets7_zero_reaction.yaml rns_pinv rns_pinv)
add_test(NAME cli.sp_posture_task COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${CASES}/sp_posture_task.yaml rns_pinv)
add_test(NAME cli.sp_posture_task_kinematic COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${CASES}/sp_posture_task.yaml --kinematic rns_pinv)
# pose goals (position and orientation) on a 10-DOF arm: eqs. (4), (6), (8) with 6 x n Jacobians
add_test(NAME cli.sp_pose COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${CASES}/sp_pose.yaml rns_pinv far_transpose split_ptp)
add_test(NAME cli.sp_pose_kinematic COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reactionless3d.py ${RNSIM}
         ${CASES}/sp_pose.yaml --kinematic rns_pinv far_transpose split_ptp)
# the planar robot's task through the spatial laws reproduces the planar laws' CSV (both modes)
add_test(NAME cli.planar_through_spatial COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_planar_spatial.py ${RNSIM}
         ${CASES}/planar_laws2d.yaml ${CASES}/planar_laws3d.yaml)
set_tests_properties(cli.spatial_run cli.capture3d cli.ets7_zero_reaction cli.capture3d_kinematic
                     cli.ets7_zero_reaction_kinematic cli.planar_through_spatial cli.sp_posture_task
                     cli.sp_posture_task_kinematic cli.sp_pose cli.sp_pose_kinematic PROPERTIES LABELS cli)
cli_case(check_bad 3 "unknown_key.yaml:10:5: .*unknown key 'kpp'" ${RNSIM} check ${CASES}/unknown_key.yaml)
# exit 4: CVODE gives up (absurd max step)
bad_plan(cvode_failure 4 "integration failed: phase 'ptp' .*CV_TOO_MUCH_WORK")
# exit 2: usage
cli_case(usage_no_args 2 "usage error: A subcommand is required" ${RNSIM})
cli_case(usage_bad_option 2 "--frobnicate" ${RNSIM} ${PLANS}/capture.yaml --frobnicate)
cli_case(usage_bad_mode 2 "--mode" ${RNSIM} ${PLANS}/capture.yaml --mode sideways)
# exit 5: --strict and a goal missed (the stall plan)
cli_case(strict_stall 5 "task failed \\(--strict\\)" ${RNSIM} ${PLANS}/stall.yaml -o out.csv --strict)
set_tests_properties(cli.strict_stall PROPERTIES ENVIRONMENT KEEP_OUTPUT=1)
# exit 6: output not writable
cli_case(output_unwritable 6 "/nonexistent/dir/out\\.csv: cannot write output" ${RNSIM} ${PLANS}/capture.yaml -o /nonexistent/dir/out.csv)

# exit 0
cli_case(help 0 "Exit codes: 0 ok, 2 usage, 3 invalid input" ${RNSIM} --help)
cli_case(run_help 0 "--report-json" ${RNSIM} run --help)
cli_case(version 0 "rnsim [0-9]+\\.[0-9]+\\.[0-9]+" ${RNSIM} --version)
cli_case(model_paper 0 "R_ex = -l_1 \\+ sum l_free = -1 \\+ 2 = 1 m" ${RNSIM} model ${PROJECT_SOURCE_DIR}/models/paper_3r.urdf)
cli_case(check_capture 0 "ok: plan 'capture', robot 'paper_3r' \\(3 joints\\), 4 phases, 45 s" ${RNSIM} check ${PLANS}/capture.yaml)
cli_case(check_outside_area 0 "warning: .*outside the accessible area" ${RNSIM} check ${CASES}/outside_area.yaml)
cli_case(stall_reported 0 "STALLED" ${RNSIM} ${PLANS}/stall.yaml -o out.csv)
cli_case(torque_open_loop 0 "push +torque" ${RNSIM} ${CASES}/torque_ok.yaml -o out.csv)
# Every other shipped plan: goals met, attitude below 1e-8 deg (all are reactionless), no
# constraint violated, a well-formed CSV (check_report.py).
foreach(p compare_far compare_split awkward_start rns_pinv rns_joint_ptp)
  add_test(NAME cli.plan_${p} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${RNSIM} ${PLANS}/${p}.yaml 1e-8)
  set_tests_properties(cli.plan_${p} PROPERTIES LABELS cli)
endforeach()

# The capture plan's report against the paper's figures, in both modes.
foreach(mode kinematic dynamic)
  add_test(NAME cli.capture_${mode}
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_capture.py ${RNSIM} ${PLANS}/capture.yaml ${mode})
  set_tests_properties(cli.capture_${mode} PROPERTIES LABELS cli)
endforeach()

# tools/plot (rnsim.plot) turns a CSV into the two figures (Debian's python3 + matplotlib);
# python/tests/test_plot.py tests the figures themselves
add_test(NAME tools.plot
  COMMAND bash -c "d=$(mktemp -d) && '${RNSIM}' '${PLANS}/compare_split.yaml' -q -o \"$d/run.csv\" && \
'${PROJECT_SOURCE_DIR}/tools/plot' \"$d/run.csv\" --format pdf && head -c 5 \"$d/run-timeline.pdf\" | grep -q '%PDF-' && \
head -c 5 \"$d/run-strobe.pdf\" | grep -q '%PDF-'; s=$?; rm -rf \"$d\"; exit $s")
set_tests_properties(tools.plot PROPERTIES LABELS cli)

# Sweeps: deterministic for any thread count, shards merge to the unsharded run, and a
# bad sweep file gets the same clear errors as plans.
add_test(NAME cli.sweep_determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_determinism.sh ${RNSIM} ${CASES}/small_sweep.yaml)
set_tests_properties(cli.sweep_determinism PROPERTIES LABELS cli)
add_test(NAME cli.sweep_determinism_spatial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_determinism.sh ${RNSIM} ${CASES}/small_sweep3d.yaml)
# (label long: the sanitizer stage, tools/fuzz --tests, leaves it out: it runs small_sweep3d
# five times for a property of the thread pool and the shard arithmetic, which
# cli.sweep_determinism checks there on the planar sweep; 43 s under ASan)
set_tests_properties(cli.sweep_determinism_spatial PROPERTIES LABELS "cli;long")
cli_case(sweep_unknown_key 3 "bad_sweep.yaml:5:29: laws\\[0\\]\\.kpp: unknown key 'kpp'" ${RNSIM} sweep ${CASES}/bad_sweep.yaml -o out.csv)
cli_case(sweep_bad_region 3 "bad_sweep_region.yaml:5:47: targets\\.random\\.region: unknown value 'middle'" ${RNSIM} sweep ${CASES}/bad_sweep_region.yaml -o out.csv)
cli_case(sweep_missing_file 3 "nope.yaml: cannot open sweep file" ${RNSIM} sweep nope.yaml -o out.csv)
cli_case(sweep_bad_shard 2 "usage error: --shard '4/3': need 1 <= K <= N" ${RNSIM} sweep ${CASES}/small_sweep.yaml --shard 4/3 -o out.csv)
# The Slurm job-array recipe of docs/sweeps.md (examples/slurm) on a private single-node
# Slurm started by the test; skipped, saying why, where Slurm and munge are not installed
# (tools/setup --slurm installs them; .ci/run does) or not as root.
if(NOT RNSIM_SANITIZE)
  add_test(NAME slurm.job_array COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/job_array.sh ${RNSIM} ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm.job_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 420)
endif()
# The reliability issue's attacks (outputs, signals, sizes, malformed input), all clean.
add_test(NAME cli.attacks COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/attack/attack.py ${RNSIM} ${PROJECT_SOURCE_DIR}/models)
set_tests_properties(cli.attacks PROPERTIES LABELS cli)
# Streaming: progress at once and a clean SIGTERM on a 10^7-case sweep; RSS flat in the cases.
if(RNSIM_SANITIZE)
  set(_rss --no-rss)
endif()
add_test(NAME cli.sweep_streaming COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_stream.py ${RNSIM}
         ${PROJECT_SOURCE_DIR}/models ${_rss})
set_tests_properties(cli.sweep_streaming PROPERTIES LABELS cli)
cli_case(sweep_merge_not_csv 3 "small_sweep.yaml:1: not an rnsim sweep CSV" ${RNSIM} sweep-merge -o out.csv ${CASES}/small_sweep.yaml)

# Foundation-issue regressions: a misspelt key is reported as the unknown key with the
# closest valid one (not as the missing required key); prismatic joints take metres.
bad_plan(misspelt_key 3 "misspelt_key.yaml:8:5: phases\\[0\\]\\.controler: unknown key 'controler' \\(did you mean 'controller'\\?\\)")
add_test(NAME cli.prismatic_units
         COMMAND ${CMAKE_COMMAND} -DRNSIM=${RNSIM} -DPLAN=${CASES}/prismatic_units.yaml -DOUT=prismatic_units.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_prismatic.cmake)
set_tests_properties(cli.prismatic_units PROPERTIES LABELS cli)
# Joint limits (URDF <limit> and the plan's joint_limits), checked per phase, --strict exit 5.
add_test(NAME cli.joint_limits COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_limits.py ${RNSIM} ${CASES})
set_tests_properties(cli.joint_limits PROPERTIES LABELS cli)
bad_plan(joint_limits_bad 3 "joint_limits_bad.yaml:6:26: joint_limits.joint1.position_deg: lower must be <= upper")
# An ambiguous end-effector (two tool frames) is an error listing them and the key to set.
bad_plan(two_tools 3 "two_tools.yaml:3:9: model\\.urdf: .*2 massless tool frames \\(camera, end_effector\\).*set model\\.end_effector\\.link")
cli_case(model_two_tools 3 "2 massless tool frames \\(camera, end_effector\\)" ${RNSIM} model ${CASES}/two_tools.urdf)
cli_case(model_two_tools_chosen 0 "end-effector 'camera'" ${RNSIM} model ${CASES}/two_tools.urdf --ee-link camera)
cli_case(two_tools_chosen 0 "hold +hold" ${RNSIM} ${CASES}/two_tools_chosen.yaml -o out.csv)
# tools/plot --sweep draws the R_ex and reach of the robot in the sweep's own CSV.
add_test(NAME tools.plot_sweep_other_robot
         COMMAND sh -c "d=$(mktemp -d) && ${RNSIM} sweep '${CASES}/other_robot_sweep.yaml' -q -j 1 -o \"$d/s.csv\" && \
'${PROJECT_SOURCE_DIR}/tools/plot' --sweep \"$d/s.csv\" > \"$d/out.txt\" && cat \"$d/out.txt\" && \
grep -q 'R_ex = 0.509902 m, full reach = 2.5099 m' \"$d/out.txt\" && test -s \"$d/s-map.png\"; s=$?; rm -rf \"$d\"; exit $s")
set_tests_properties(tools.plot_sweep_other_robot PROPERTIES LABELS cli)
# ... and a spatial robot's sweep map: its reach, one panel per law and grid z level
add_test(NAME tools.plot_sweep_spatial
         COMMAND sh -c "d=$(mktemp -d) && ${RNSIM} sweep '${CASES}/small_sweep3d.yaml' -q -j 1 -o \"$d/s.csv\" && \
'${PROJECT_SOURCE_DIR}/tools/plot' --sweep \"$d/s.csv\" > \"$d/out.txt\" && cat \"$d/out.txt\" && \
grep -q 'full reach = 2.297 m' \"$d/out.txt\" && test -s \"$d/s-map.png\"; s=$?; rm -rf \"$d\"; exit $s")
# (label long: left out under the sanitizers, 24 s there; the spatial sweep code runs under
# them in SpatialSweep.*, the figure code in tools.plot_sweep_other_robot)
set_tests_properties(tools.plot_sweep_spatial PROPERTIES LABELS "cli;long")
# docs/plan.md's controller table is the registry's (rnsim controllers)
add_test(NAME cli.docs_controller_table COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_table.sh ${RNSIM} ${PROJECT_SOURCE_DIR}/docs/plan.md)
set_tests_properties(cli.docs_controller_table PROPERTIES LABELS cli)
cli_case(controllers 0 "\\| `rns_joint_ptp` \\|" ${RNSIM} controllers)
add_test(NAME cli.umbrella_header COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.sh ${PROJECT_SOURCE_DIR}/include)
set_tests_properties(cli.umbrella_header PROPERTIES LABELS cli)
# Output files never destroy or corrupt anything (devices, links, inputs, signals, write errors, quoting).
add_test(NAME cli.output_safety COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py ${RNSIM} ${PROJECT_SOURCE_DIR}/models)
set_tests_properties(cli.output_safety PROPERTIES LABELS cli TIMEOUT 120)
# Reliability: duplicate keys, integers checked before any cast, non-regular and over-long
# input names: all exit 3 with file:line:col and key.
bad_plan(dup_key 3 "dup_key.yaml:4:46: phases\\[0\\]\\.duration: duplicate key 'duration' \\(first given at 4:33\\)")
bad_plan(dup_model 3 "dup_model.yaml:2:1: model: duplicate key 'model' \\(first given at 1:1\\)")
bad_plan(huge_steps 3 "huge_steps.yaml:3:29: integrator\\.max_num_steps: must be between 1 and 1000000000, got '1e19'")
bad_plan(long_urdf_name 3 "long_urdf_name.yaml:1:15: model\\.urdf: URDF file '.*x+\\.urdf': File name too long")
bad_plan(nonscalar_key 3 "nonscalar_key.yaml:2:3: \\(top level\\): a key must be a plain name")
cli_case(check_dev_zero 3 "/dev/zero: the plan file is not a regular file" ${RNSIM} check /dev/zero)
cli_case(model_dev_zero 3 "/dev/zero: the URDF file is not a regular file" ${RNSIM} model /dev/zero)
cli_case(sweep_count_huge 3 "sweep_count_huge.yaml:3:26: starts\\.random\\.count: must be between 1 and 100000000, got '1e300'"
         ${RNSIM} sweep ${CASES}/sweep_count_huge.yaml -o out.csv)
cli_case(sweep_count_fraction 3 "sweep_count_fraction.yaml:3:26: starts\\.random\\.count: must be a whole number, got '0\\.5'"
         ${RNSIM} sweep ${CASES}/sweep_count_fraction.yaml -o out.csv)
cli_case(sweep_seed_huge 3 "sweep_seed_huge.yaml:3:35: starts\\.random\\.seed: must be between 0 and 9007199254740992"
         ${RNSIM} sweep ${CASES}/sweep_seed_huge.yaml -o out.csv)
cli_case(sweep_grid_huge 3 "sweep_grid_huge.yaml:4:28: targets\\.grid\\.x\\[2\\]: must be between 1 and 100000000, got '3e9'"
         ${RNSIM} sweep ${CASES}/sweep_grid_huge.yaml -o out.csv)
# Momentum drift is a constraint (rtol 0.5: the integration cannot be trusted), and an
# overflowing model says what is not finite.
add_test(NAME cli.momentum_drift COMMAND ${CMAKE_COMMAND} -E env KEEP_OUTPUT=1 ${EXPECT} 5 "task failed" --
         ${RNSIM} ${CASES}/rtol_loose.yaml --no-csv --strict)
set_tests_properties(cli.momentum_drift PROPERTIES LABELS cli)
cli_case(momentum_drift_reported 0 "angular momentum drift [0-9.e+-]+ N m s > 1e-06 of the momentum scale" ${RNSIM} ${CASES}/rtol_loose.yaml --no-csv)
bad_plan(huge_payload 4 "phase 'b' at t = 2 s: split-joint law: m~wm is not finite")
add_test(NAME cli.sweep_merge_strict COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_merge.sh ${RNSIM} ${CASES}/small_sweep.yaml)
set_tests_properties(cli.sweep_merge_strict PROPERTIES LABELS cli)
# An absurd output (output_dt 1e-300, duration 1e12) is refused before simulating.
bad_plan(huge_output 3 "huge_output.yaml:3:25: simulation\\.output_dt: the trajectory CSV would be about 8\\.16e\\+293 GB")
bad_plan(huge_duration 3 "huge_duration.yaml: phases\\[\\]\\.duration / simulation\\.output_dt: the trajectory CSV would be about 40800000 GB")
# URDF numbers urdfdom would silently read as 0, and text TinyXML would read past: exit 3
# naming the file, line, element and attribute. Comments are not checked.
cli_case(urdf_bad_ixx 3 "bad_ixx\\.urdf:13: <inertia ixx=\"abc\">: expected finite numbers" ${RNSIM} model ${CASES}/bad_ixx.urdf)
cli_case(urdf_bad_izz_nan 3 "bad_izz_nan\\.urdf:13: <inertia izz=\"nan\">: expected finite numbers" ${RNSIM} model ${CASES}/bad_izz_nan.urdf)
cli_case(urdf_bad_mass_unit 3 "bad_mass_unit\\.urdf:12: <mass value=\"20kg\">: expected finite numbers" ${RNSIM} model ${CASES}/bad_mass_unit.urdf)
cli_case(urdf_truncated_utf8 3 "truncated_utf8\\.urdf:1: malformed or truncated UTF-8 at byte 4" ${RNSIM} model ${CASES}/truncated_utf8.urdf)
cli_case(urdf_comment_ok 0 "end-effector 'camera'" ${RNSIM} model ${CASES}/comment_ok.urdf --ee-link camera)
add_test(NAME cli.urdf_sizes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_urdf_sizes.sh ${RNSIM})
set_tests_properties(cli.urdf_sizes PROPERTIES LABELS cli TIMEOUT 120)
