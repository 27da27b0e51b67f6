# moveit_resources' Fanuc M-10iA through its MoveIt config (docs/own_robot.md, "From a MoveIt
# config"): the URDF and SRDF by package://, the planning group `manipulator` as the chain and
# the named state `all-zeros` as the start. Needs ROS_PACKAGE_PATH (or --package-path) at a
# checkout of github.com/ros-planning/moveit_resources, e.g.
#   ROS_PACKAGE_PATH=~/moveit_resources manipopt solve configs/moveit/fanuc_manipulator.yaml
robot:
  urdf: package://moveit_resources_fanuc_description/urdf/fanuc.urdf
  srdf: package://moveit_resources_fanuc_moveit_config/config/fanuc.srdf
  group: manipulator
trajectory: {duration: 5, support_states: 11}
start: {position: all-zeros}
goal: {position: [0.8, 0.3, -0.2, 0.5, -0.6, 0.4]}
obstacles:
  - {name: ball, shape: sphere, radius: 0.15, position: [0.9, 0.3, 1.2]}
