# A sweep of another robot (the camera frame of two_tools.urdf: ../../tests/cli/cases/R_ex = 0.51 m), so that
# tools/plot must draw that robot's disc, not the paper's.
name: other_robot
model: {urdf: ../../tests/cli/cases/two_tools.urdf, end_effector: {link: camera}}
time_limit: 5
laws: [{controller: split_ptp}]
starts: {random: {count: 1, seed: 3}, exclude: {joint: 3, min_abs_deg: 20, max_abs_deg: 160}}
targets: {random: {count: 4, seed: 5, region: any}}
