# End-to-end tests of the `vereshchagin` program: each runs it once (from the source directory, so
# paths in messages read "tests/cli/tasks/..." and "robots/...") and checks the exit status, stdout,
# stderr and, for results, fields of the JSON (run_cli_test.cmake). All names start with "cli." so
# that `ctest -R cli` selects them.

if(NOT TARGET vereshchagin_cli)
  return()  # VERESHCHAGIN_BUILD_CLI=OFF
endif()
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(STATUS "CLI tests skipped: they read JSON with string(JSON), which needs CMake >= 3.19")
  return()
endif()

set(cli_driver ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.cmake)
set(kuka robots/kuka_lwr.urdf)
set(tasks tests/cli/tasks)
set(bad tests/cli/tasks/bad)

# cli_test(<name> ARGS <arg>... EXIT <status> [STDOUT_HAS <s>...] [STDERR_HAS <s>...] [JSON <check>...]
#          [STDERR_ONE_LINE] [STDOUT_EMPTY] [INPUT <file>] [WORKING_DIRECTORY <dir>])
function(cli_test name)
  cmake_parse_arguments(T "STDERR_ONE_LINE;STDOUT_EMPTY" "EXIT;INPUT;WORKING_DIRECTORY" "ARGS;STDOUT_HAS;STDERR_HAS;JSON" ${ARGN})
  if(NOT DEFINED T_WORKING_DIRECTORY)
    set(T_WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  list(JOIN T_ARGS "|" args)
  list(JOIN T_STDOUT_HAS "|" stdout_has)
  list(JOIN T_STDERR_HAS "|" stderr_has)
  list(JOIN T_JSON "|" json)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND}
                   "-DCLI=$<TARGET_FILE:vereshchagin_cli>" "-DARGS=${args}" "-DEXPECT_EXIT=${T_EXIT}"
                   "-DSTDOUT_HAS=${stdout_has}" "-DSTDERR_HAS=${stderr_has}" "-DJSON_CHECKS=${json}"
                   "-DSTDERR_ONE_LINE=${T_STDERR_ONE_LINE}" "-DSTDOUT_EMPTY=${T_STDOUT_EMPTY}" "-DINPUT=${T_INPUT}"
                   -P ${cli_driver}
           WORKING_DIRECTORY ${T_WORKING_DIRECTORY})
endfunction()

# cli_bad_task(<name> <expected message after "<task file>: ">): exit 2, one line naming file and field.
function(cli_bad_task name message)
  cli_test(error.${name} ARGS solve ${kuka} ${bad}/${name}.json EXIT 2
           STDERR_HAS "${bad}/${name}.json: ${message}" STDERR_ONE_LINE STDOUT_EMPTY)
endfunction()

# --- command line ----------------------------------------------------------------------------------
cli_test(usage.no_arguments EXIT 2 STDERR_HAS "usage: vereshchagin solve")
cli_test(usage.unknown_command ARGS frobnicate EXIT 2 STDERR_HAS "unknown command 'frobnicate'" "usage:" STDOUT_EMPTY)
cli_test(usage.unknown_option ARGS solve ${kuka} ${tasks}/kuka_singular.json --verbose EXIT 2
         STDERR_HAS "unknown option '--verbose'" "usage:" STDOUT_EMPTY)
cli_test(usage.argument_count ARGS solve ${kuka} EXIT 2 STDERR_HAS "solve takes 2 arguments" "usage:" STDOUT_EMPTY)
cli_test(usage.bad_policy_flag ARGS solve ${kuka} ${tasks}/kuka_singular.json --policy qr EXIT 2
         STDERR_HAS "--policy: unknown policy 'qr'" STDOUT_EMPTY)
cli_test(help ARGS --help EXIT 0 STDOUT_HAS "usage: vereshchagin solve ROBOT.urdf TASK.json" "vereshchagin info" "exit status")
# Output that cannot be written (a full disk) is exit status 1 for every command, not 0.
foreach(command --help --version demo spatial "info ${kuka}" "solve ${kuka} ${tasks}/kuka_feasible.json")
  string(MAKE_C_IDENTIFIER "${command}" id)
  add_test(NAME cli.output_lost.${id}
           COMMAND sh -c "\"$0\" ${command} > /dev/full; test $? -eq 1" $<TARGET_FILE:vereshchagin_cli>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# --- demo and info ---------------------------------------------------------------------------------
# Both scenarios: the KUKA LWR stretched (one set, three directions lost), then the two-armed torso, a
# tree with a set on each gripper, where the folded left arm loses one direction of its own set only.
cli_test(demo ARGS demo EXIT 0 STDOUT_HAS "rank 6 of 6, full_rank" "rank 3 of 6" "lost directions: linear y, linear z, angular x"
         "Two-armed torso" "[0] left_tool0   keep the gripper's orientation" "rank 5 of 6, singular"
         "[0] left_tool0   lost: angular x" "[1] right_tool0  lost: none"
         # The third scenario: the stretched KUKA on a fixed, a planar and a floating base.
         "fixed    base: 7 DoF (nq = 7), rank 3 of 6, singular" "planar   base: 10 DoF (nq = 10), rank 4 of 6, singular"
         "lost directions: linear z, angular x" "floating base: 13 DoF (nq = 14), rank 6 of 6, full_rank")
# From elsewhere the demo finds robots/ in the source tree.
cli_test(demo.from_build_dir ARGS demo EXIT 0 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
         STDOUT_HAS "${PROJECT_SOURCE_DIR}/robots/kuka_lwr.urdf" "rank 3 of 6" "linear y, linear z, angular x"
                    "${PROJECT_SOURCE_DIR}/robots/torso_two_arms.urdf" "lost: angular x")
cli_test(info.kuka ARGS info ${kuka} EXIT 0
         STDOUT_HAS "root link    link_0" "tip links    tool0" "DoF          7" "total mass   16 kg"
                    "joint_tool0" "link_7 -> tool0" "6 link_7")
cli_test(info.kuka_floating ARGS info ${kuka} --base floating EXIT 0
         STDOUT_HAS "root link    world" "DoF          13" "nq, nv       14, 13" "root_joint" "floating" "world -> link_0"
                    "7/6    joint_a1" "13/12  joint_a7")
cli_test(info.base_unknown ARGS info ${kuka} --base flying EXIT 2 STDERR_HAS "--base: unknown base 'flying'")
# KDL's LWR has a massless link_0 with one joint: a free-flyer there would undo joint_a1 (M singular).
cli_test(error.floating_base_repeats_a_joint ARGS info robots/kuka_lwr_kdl.urdf --allow-nonphysical-inertia --base floating
         EXIT 2 STDERR_HAS "robots/kuka_lwr_kdl.urdf" "a floating root joint would repeat the motion of joint 'joint_a1'")
cli_test(info.biped ARGS info robots/biped.urdf --base floating EXIT 0
         STDOUT_HAS "root link    world" "nq, nv       20, 19" "left_sole" "right_sole")
cli_test(info.tree ARGS info robots/torso_two_arms.urdf EXIT 0
         STDOUT_HAS "root link    torso" "left_tool0, right_tool0" "DoF          9" "total mass   38.9 kg"
                    "prismatic" "[0 0.6 0.8]" "8   right_wrist_joint")

# --- solving ---------------------------------------------------------------------------------------
# The reference case (docs/singularity.md, "The KUKA example"): KUKA stretched, tool fully constrained -> rank 3 of 6.
cli_test(solve.kuka_singular ARGS solve ${kuka} ${tasks}/kuka_singular.json EXIT 0
         JSON ". keys joints,policy,qdd,tau_constraint,tau_command,nu,constraint_wrenches,link_accelerations,singularity"
              "singularity keys constraints,rank,status,singular_values,condition_number,lost_combinations,lost_directions,unmet,rank_by_joint,singular_values_source,inverse_effective_masses,lost_in_words,thresholds"
              "joints # 7" "joints.6 = joint_a7" "policy = svd" "qdd # 7" "nu # 6" "link_accelerations # 8"
              "constraint_wrenches.0.frame = base_aligned" "constraint_wrenches.0.wrench # 6"
              "singularity.constraints = 6" "singularity.rank = 3" "singularity.status = singular"
              "singularity.singular_values # 6" "singularity.singular_values.3 in -1e-12,1e-12"
              "singularity.lost_combinations # 3" "singularity.lost_combinations.0 # 6" "singularity.lost_directions # 3"
              "singularity.lost_directions.0 keys direction,constraint,link,frame,wrench,in_words"
              "singularity.lost_directions.0.link = link_7" "singularity.unmet # 6" "singularity.rank_by_joint # 7"
              "singularity.rank_by_joint.0 = 3" "singularity.singular_values_source = policy"
              "singularity.lost_in_words.0.lost = linear y, linear z, angular x")
cli_test(solve.kuka_singular_text ARGS solve ${kuka} ${tasks}/kuka_singular.json --format text EXIT 0
         STDOUT_HAS "rank 3 of 6: singular" "[0] link_7 (base_aligned): linear y, linear z, angular x" "condition number"
                    "rank by joint" "joint_a7")
# Floating and planar bases (docs/task-format.md, "The base"): q, qd and tau lengths, the names of
# every coordinate, rank_by_joint per movable joint (the base once), and what each base gives back.
# A planar joint of the URDF is a multi-DoF joint too: the extensions name the entries of q and the joints.
cli_test(solve.urdf_planar_joint_extensions ARGS solve robots/kuka_lwr_mobile.urdf ${tasks}/empty.json EXIT 0
         JSON "base = fixed" "movable_joints # 8" "movable_joints.0 = base_planar" "configuration # 10"
              "configuration.0 = base_planar.x")
cli_test(solve.kuka_floating_base ARGS solve ${kuka} ${tasks}/kuka_floating_stretched.json EXIT 0
         JSON "base = floating" "joints # 13" "joints.0 = root_joint.vx" "joints.5 = root_joint.wz" "joints.6 = joint_a1"
              "configuration # 14" "configuration.3 = root_joint.qw" "configuration.7 = joint_a1" "movable_joints # 8"
              "movable_joints.0 = root_joint" "qdd # 13" "tau_constraint.2 in 156.959,156.961" "singularity.rank = 6"
              "singularity.status = full_rank" "singularity.rank_by_joint # 8" "singularity.rank_by_joint.0 = 6"
              "singularity.rank_by_joint.1 = 3")
cli_test(solve.kuka_planar_base ARGS solve ${kuka} ${tasks}/kuka_planar_stretched.json EXIT 0
         JSON "base = planar" "joints # 10" "joints.2 = root_joint.theta" "configuration # 10" "singularity.rank = 4"
              "singularity.rank_by_joint.0 = 4" "singularity.lost_in_words.0.lost = linear z, angular x")
cli_test(solve.kuka_floating_base_text ARGS solve ${kuka} ${tasks}/kuka_floating_stretched.json --format text EXIT 0
         STDOUT_HAS "on a floating base (8 movable joints, 9 links), nq = 14, nv = 13" "q (14 numbers, base floating):"
                    "root_joint.qw" "rank 6 of 6")
# The policy from the file, and the flag overriding it.
cli_test(solve.policy_from_file ARGS solve ${kuka} ${tasks}/kuka_singular_rrqr.json EXIT 0
         JSON "policy = rrqr" "singularity.rank = 3" "singularity.status = singular" "singularity.singular_values_source = recomputed")
cli_test(solve.policy_flag_overrides ARGS solve ${kuka} ${tasks}/kuka_singular_rrqr.json --policy=ldlt EXIT 0
         JSON "policy = ldlt" "singularity.rank = 3" "singularity.lost_in_words.0.lost = linear y, linear z, angular x")
# All three frames, a classical row, velocities and torques: feasible, every row met.
cli_test(solve.kuka_feasible ARGS solve ${kuka} ${tasks}/kuka_feasible.json EXIT 0
         JSON "joints # 7" "link_accelerations # 9" "link_accelerations.tool0 # 6" "nu # 5" "constraint_wrenches # 3"
              "constraint_wrenches.1.link = link_4" "constraint_wrenches.1.frame = link" "constraint_wrenches.2.frame = base"
              "singularity.rank = 5" "singularity.status = full_rank" "singularity.lost_combinations # 0"
              "singularity.unmet.0 in -1e-9,1e-9" "singularity.unmet.2 in -1e-9,1e-9" "singularity.unmet.4 in -1e-9,1e-9"
              "tau_command.0 in 1.4104113934,1.4104113935")
# The tip form (extractChain) and the tip-less form (extractSubtree) of one task give the same numbers.
foreach(form kuka_feasible kuka_feasible_no_tip)
  cli_test(solve.tip_forms.${form} ARGS solve ${kuka} ${tasks}/${form}.json EXIT 0
           JSON "joints # 7" "link_accelerations # 9" "singularity.rank = 5" "qdd.0 in 0.30964608762,0.30964608763"
                "qdd.6 in -44.617986213373,-44.617986213372" "nu.0 in -33.564324213748,-33.564324213747"
                "nu.4 in -0.28286007279084,-0.28286007279082" "tau_constraint.3 in 12.226388618119,12.226388618120"
                "tau_command.0 in 1.4104113934,1.4104113935")
endforeach()
# A tree without "tip": joints in depth-first order, constraints on both tools.
cli_test(solve.tree_two_tools ARGS solve robots/torso_two_arms.urdf ${tasks}/tree_two_tools.json EXIT 0
         JSON "joints # 9" "joints.0 = waist_joint" "joints.1 = left_shoulder_joint" "joints.5 = right_shoulder_joint"
              "link_accelerations # 13" "link_accelerations.right_tool0 # 6" "nu # 5"
              "constraint_wrenches.0.link = left_tool0" "constraint_wrenches.1.link = right_tool0"
              "singularity.rank = 5" "singularity.rank_by_joint.0 = 5" "singularity.rank_by_joint.1 = 3"
              "singularity.unmet.3 in -1e-9,1e-9")
# Which set lost what, on a tree: the folded left arm (the demo's second scenario at s = 0).
cli_test(solve.tree_lost_by_set ARGS solve robots/torso_two_arms.urdf ${tasks}/tree_left_arm_folded.json EXIT 0
         JSON "singularity.rank = 5" "singularity.status = singular" "singularity.lost_combinations # 1"
              "singularity.lost_directions # 1" "singularity.lost_directions.0.constraint = 0"
              "singularity.lost_in_words # 1" "singularity.lost_in_words.0 keys constraint,link,frame,lost,axis_aligned,basis"
              "singularity.lost_in_words.0.constraint = 0" "singularity.lost_in_words.0.link = left_tool0"
              "singularity.lost_in_words.0.lost = angular x" "singularity.lost_in_words.0.axis_aligned = ON"
              "singularity.lost_in_words.0.basis # 1" "singularity.unmet.3 in -1e-9,1e-9" "singularity.unmet.5 in -1e-9,1e-9")
cli_test(solve.tree_lost_by_set_text ARGS solve robots/torso_two_arms.urdf ${tasks}/tree_left_arm_folded.json --format text EXIT 0
         STDOUT_HAS "rank 5 of 6: singular" "[0] left_tool0 (base_aligned): angular x" "the tree below torso")
# No constraints, an external wrench: forward dynamics, checked against the closed form of the 2R arm.
cli_test(solve.external_wrench ARGS solve robots/planar_2r.urdf ${tasks}/planar_2r_external_wrench.json EXIT 0
         JSON "qdd.0 in -19.7466667,-19.7466666" "qdd.1 in 75.8779166,75.8779167" "nu # 0" "constraint_wrenches # 0"
              "tau_constraint.0 in -1e-12,1e-12" "singularity.constraints = 0" "singularity.rank = 0"
              "singularity.status = full_rank" "singularity.singular_values # 0" "singularity.lost_combinations # 0"
              "singularity.rank_by_joint # 2")
# KDL's VereshchaginTest (orocos_kdl tests/solvertest.cpp), read from standard input.
cli_test(solve.kdl_vereshchagin_test ARGS solve robots/kuka_lwr_kdl.urdf - --allow-nonphysical-inertia
         INPUT ${PROJECT_SOURCE_DIR}/${tasks}/kdl_vereshchagin_test.json EXIT 0
         JSON "qdd.0 in 573.3893,573.3905" "qdd.6 in 1443.9170,1443.9200" "nu.0 in 669692.6,669694.0"
              "nu.3 in 573.9043,573.9054" "tau_constraint.1 in -5447.62,-5447.60" "singularity.rank = 4")

# --- a deep chain: 100,000 links through info and solve with the default stack ----------------------
# (the model builder used to recurse once per link and overflow the stack at about 65,000 links; the
# report and the JSON writer used to be quadratic in the number of links).
add_executable(vereshchagin_make_chain make_chain.cpp)
vereshchagin_target_warnings(vereshchagin_make_chain)
add_test(NAME cli.deep_chain_100000
         COMMAND ${CMAKE_COMMAND} "-DMAKE_CHAIN=$<TARGET_FILE:vereshchagin_make_chain>"
                 "-DCLI=$<TARGET_FILE:vereshchagin_cli>" -DLINKS=100000 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/deep_chain
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/deep_chain.cmake)

# --- bad input: exit 2, one line on stderr naming the file and the field ---------------------------
cli_bad_task(unknown_field "contraints: unknown field (did you mean 'constraints'?)")
cli_bad_task(wrong_type "q: expected an array of numbers, got a string")
cli_bad_task(q_length "q: expected 7 numbers, got 5")
cli_bad_task(base_unknown "base: unknown base 'flying' (expected fixed, floating or planar)")
cli_bad_task(q_length_floating "q: expected 14 numbers, got 7 (one per configuration coordinate of the chain 'link_0' -> 'link_7' on a floating base)")
cli_bad_task(qd_length_floating "qd: expected 13 numbers, got 14 (one per velocity coordinate of the chain 'link_0' -> 'link_7' on a floating base)")
cli_bad_task(non_unit_quaternion "q: entries 3 to 6 (the quaternion qw, qx, qy, qz of joint 'root_joint') have norm 1.1: a unit quaternion is needed")
cli_bad_task(direction_length "constraints[0].directions[2]: expected 6 numbers, got 5")
cli_bad_task(zero_direction "constraints[0].directions[1]: zero direction")
cli_bad_task(empty_directions "constraints[0].directions: expected at least one direction")
cli_bad_task(energy_length "constraints[0].acceleration_energy: expected 3 numbers, got 2")
cli_bad_task(unknown_link "constraints[0].link: unknown link 'link_9'")
cli_bad_task(link_off_chain "external_wrenches[0].link: link 'link_7' is not part of the chain 'link_0' -> 'link_4'")
cli_bad_task(non_finite "q[1]: not a finite number (1e999)")
cli_bad_task(missing_frame "external_wrenches[0]: missing field 'frame'")
cli_bad_task(unknown_frame "constraints[0].frame: unknown frame 'world'")
cli_bad_task(unknown_acceleration "constraints[0].acceleration: unknown acceleration 'inertial'")
cli_bad_task(unknown_policy "policy: unknown policy 'qr'")
cli_bad_task(invalid_json "invalid JSON at line 3, column 17")
cli_bad_task(duplicate_key "q: given twice")
# A rotor inertia on a body of the free-flyer was dropped without a word (only the last entry was checked).
cli_bad_task(rotor_inertia_on_floating_base "rotor_inertia: rotor inertias: entry 0 belongs to joint 'root_joint', a floating joint")
# A file that is no XML at all, and a URDF path the file system refuses (a name longer than 255 bytes):
# they were "Error document empty" and "file not found".
cli_test(error.urdf_not_xml ARGS info ${tasks}/kuka_feasible.json EXIT 2
         STDERR_HAS "${tasks}/kuka_feasible.json: not an XML document: no element found (is this a URDF file?)" STDERR_ONE_LINE STDOUT_EMPTY)
string(REPEAT "x" 300 long_name)
cli_test(error.urdf_name_too_long ARGS info robots/${long_name}.urdf EXIT 2
         STDERR_HAS "${long_name}.urdf: cannot access the file (File name too long)" STDERR_ONE_LINE STDOUT_EMPTY)
# 100,000 rows: refused before the solver allocates 400 GB (it was an internal error, std::bad_alloc).
add_test(NAME cli.error.rows_beyond_memory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rows_beyond_memory.sh $<TARGET_FILE:vereshchagin_cli> ${PROJECT_SOURCE_DIR})
# A NUL in a name is shown, not the end of the message (what() is a C string).
cli_bad_task(nul_in_name "root: unknown link 'a\\u0000b' (not in ${kuka})")
# Rows of size 1e300 overflow the coupling matrix: an overflow, not a singular task (it said rank 0).
cli_bad_task(overflowing_direction "the results are not finite numbers: the task's values are too extreme to solve")
cli_test(error.missing_task_file ARGS solve ${kuka} ${tasks}/no_such_task.json EXIT 2
         STDERR_HAS "${tasks}/no_such_task.json: cannot open" STDERR_ONE_LINE STDOUT_EMPTY)
# Non-physical models the opt-out loads: a joint moving nothing is still refused, and an indefinite
# mass matrix is reported (both used to print null instead of numbers).
cli_test(error.nonphysical_joint_moving_nothing ARGS solve robots/malformed/massless_leaf.urdf ${tasks}/empty.json
         --allow-nonphysical-inertia EXIT 2 STDERR_HAS "massless_leaf.urdf: " "joint 'joint_1' moves no mass"
         STDERR_ONE_LINE STDOUT_EMPTY)
cli_test(error.indefinite_mass_matrix ARGS solve tests/cli/robots/indefinite_two_link.urdf ${tasks}/empty.json
         --allow-nonphysical-inertia EXIT 2
         STDERR_HAS "indefinite_two_link.urdf: the mass matrix is not positive definite" "joint 'joint_2'"
         STDERR_ONE_LINE STDOUT_EMPTY)
cli_test(error.invalid_urdf ARGS solve robots/malformed/negative_mass.urdf ${tasks}/kuka_singular.json EXIT 2
         STDERR_HAS "robots/malformed/negative_mass.urdf: " "link_1" STDERR_ONE_LINE STDOUT_EMPTY)
