// The config schema: every key of a scenario YAML, with its default and meaning, in the order
// of docs/config.md's key table (which is generated from it: `manipopt keys`).
#include <manipopt/solver/config_schema.h>

#include <algorithm>

namespace manipopt {

const std::vector<ConfigKey>& ConfigSchema() {
  static const std::vector<ConfigKey> keys = {
      {"description", "—", "free text"},
      {"robot", "", "", ConfigKey::Kind::kSection},
      {"robot.urdf", "required", "URDF file"},
      {"robot.base", "URDF root", "base link of the chain"},
      {"robot.tip", "default tip (docs/kinematics.md)", "tip link of the chain"},
      {"robot.package_paths", "[]",
       "folders searched for the URDF's `package://PKG/…` meshes, before `ROS_PACKAGE_PATH` and "
       "`AMENT_PREFIX_PATH` (relative to this file; docs/own_robot.md). The CLI's `--package-path` "
       "adds to them"},
      {"robot.fixed_joints", "{}",
       "positions of movable joints off the chain (a gripper's fingers), `{joint: position}` in "
       "rad or m, within the joint's limits. The links beyond such joints move with the chain "
       "link they hang from, held there; joints not given are held at zero (or the limit nearest "
       "it); a joint that mimics another follows it. report.json lists them as `held_joints`"},
      {"trajectory", "", "", ConfigKey::Kind::kSection},
      {"trajectory.duration", "10",
       R"md(T [s], 1e-3 … 1e6; or `auto`: T = max(1 s, max_j \|θ_goal,j − θ_start,j\| / (0.25·v_max,j)), rounded up to a whole output step, from the goal configuration (with `goal.end_effector`, the chosen IK solution); with the planner's path, joint j's distance is the path's length times joint j's largest share of a segment. The quarter leaves room for the rest-to-rest profile (peak ≈ 1.5× average) and the manipulability detour; more than 200000 output samples is an error). A number is the task's time: retiming never moves it (`limits.retime`); without the key, T is 10 s and may be retimed)md"},
      {"trajectory.support_states", "11", "N+1 support states (2 … 10000), equally spaced in time"},
      {"trajectory.interpolated_per_interval", "8",
       "interpolated evaluation points inside each interval (0 … 1000; at most 100000 evaluation "
       "points in all); they carry the manipulability and limit factors"},
      {"trajectory.qc", "1e5",
       "GP power-spectral density Qc: a number (·I), a list of n (diagonal) or an n×n SPD matrix. "
       "Larger is a weaker smoothness prior. Scale 1e-12 … 1e12. The default is the paper's; "
       "against a strong manipulability factor (small Σ_S) it is nearly inert, and the Fig. 3 "
       "scenario uses 1e-3 so that smoothness and manipulability trade off (docs/results.md)"},
      {"start", "", "the first support state (its rows below); `goal` is the last",
       ConfigKey::Kind::kSection},
      {"start.position", "required", "θ(0), n values"},
      {"start.fixed", "true",
       "hold the position exactly (see below); `false` uses a Gaussian prior with `covariance`"},
      {"start.velocity", "zeros",
       "θ̇(0): n values (held exactly by default: at rest unless given), or `free` to leave it to "
       "the optimiser. A given velocity above a joint's speed limit is refused before solving"},
      {"start.covariance", "1e-3", "position prior variance when `fixed: false`"},
      {"start.velocity_covariance", "none",
       "giving it turns the held velocity into a soft Gaussian prior of this variance (an opt-in: "
       "`start_kept` then does not check the velocity)"},
      {"start.velocity_fixed", "true",
       "hold the velocity exactly at `velocity`; `false` is a soft prior (of "
       "`velocity_covariance`, default `covariance`); contradicts `velocity: free` and "
       "`velocity_covariance` when true"},
      {"goal", "", "the last support state", ConfigKey::Kind::kSection},
      {"goal.*", "as `start.*`", "the same for the last support state", ConfigKey::Kind::kSameAs,
       "start"},
      {"goal.position", "required",
       "θ(T), n values; or `free` with an `end_effector_path`: the end state is left to the "
       "optimiser (no goal at all means the same). A free goal's velocity is free too unless "
       "given"},
      {"goal.end_effector", "none",
       "reach a tip position [x, y, z] (base frame, m), or a pose (the map below), instead of a "
       "configuration; `goal.position` is then not given. The goal configuration is the "
       "inverse-kinematics solution (of "
       "`initialization.ik_solutions`) whose straight line from the start has the highest minimum "
       "manipulability over the support and interpolated states (at least 8 per interval); it "
       "becomes a soft prior (`goal.covariance`), an end-effector factor holds the tip, and the "
       "final velocity is held at zero (unless `velocity: free` or a `velocity_covariance`). When "
       "the other factors pull the tip more than half `requirements.tip_tolerance` off the target, "
       "the end-effector factor is stiffened ×100 and the solve resumed, until it holds "
       "(docs/method.md §8); a pose's rotation likewise, to half its orientation tolerance. "
       "With obstacles, IK solutions nearer than `requirements.min_clearance` to them (or in "
       "self-collision) are dropped first, and those within `initialization.planner.clearance` "
       "ranked after the rest. With `initialization.method: planner` each candidate plans to a "
       "ranked solution in turn (`initialization.candidates`). A target no IK start reaches, or "
       "whose every solution collides, is an error (exit 2)",
       ConfigKey::Kind::kSection},
      {"goal.end_effector.position", "required",
       "with the map form of `goal.end_effector` (a pose goal): the tip position [x, y, z] [m]"},
      {"goal.end_effector.orientation", "none",
       "the tip orientation as a unit quaternion [qx, qy, qz, qw] (ROS order), base frame; the "
       "goal is then a pose: an SE(3) factor holds position and rotation (the log of the "
       "rotation error, docs/method.md §7), and the IK solutions are poses"},
      {"goal.end_effector.rpy", "none",
       "the orientation as fixed-axis roll, pitch, yaw [rad] (URDF's convention, R = "
       "Rz(yaw)·Ry(pitch)·Rx(roll)) instead of a quaternion"},
      {"goal.end_effector.free_axis", "none",
       "`x`, `y` or `z`: only that tool axis is held to the orientation's, any rotation about it "
       "is free (a drill, a suction cup)"},
      {"goal.end_effector.tolerance", "", "what `end_effector_reached` allows",
       ConfigKey::Kind::kSection},
      {"goal.end_effector.tolerance.position", "`requirements.tip_tolerance`",
       "the tip's largest distance from the position [m]"},
      {"goal.end_effector.tolerance.orientation", "0.01",
       "the largest rotation angle from the orientation [rad] (with a free axis: the angle "
       "between the tool axis and the goal's)"},
      {"goal.end_effector_covariance", "1e-8", "σ² [m²] of that end-effector factor (σ = 0.1 mm)"},
      {"goal.end_effector_orientation_covariance", "1e-6",
       "σ² [rad²] of a pose goal's rotation residual (σ = 1 mrad)"},
      {"manipulability", "",
       "the paper's log-manipulability factor h = log((m_max+c)/(m+c)), residual h/√Σ_S",
       ConfigKey::Kind::kSection},
      {"manipulability.enabled", "true", "add the factor"},
      {"manipulability.covariance", "1e-4", "Σ_S > 0; smaller weights manipulability more"},
      {"manipulability.c", "0.03", "c > 0; caps the log's growth as m → 0 (see below)"},
      {"manipulability.m_max", "`auto`",
       "a number > 0, or `auto`: estimated for the robot (below)"},
      {"manipulability.rows", "`all`",
       "`all` (the paper's), `translational` or `rotational` rows of J"},
      {"manipulability.interpolated", "true", "also on the interpolated states"},
      {"state_priors", "[]", "list of priors on intermediate support states",
       ConfigKey::Kind::kSection},
      {"state_priors.K.index", "required", "support state 0 … N"},
      {"state_priors.K.mean", "`initial`",
       "n values, or `initial`: the initial trajectory's position there"},
      {"state_priors.K.covariance", "1e-3", "position prior variance"},
      {"state_priors.K.velocity_covariance", "none",
       "adds a prior on the initial trajectory's velocity there"},
      {"end_effector_waypoints", "none",
       "tip targets at given times, a list of maps: each is held by an end-effector factor (a "
       "position, or an SE(3) pose factor with an orientation) on the support or interpolated "
       "state at its time, and `waypoints_reached` checks each at its time (times stretched by "
       "retiming, if any). A factor pulled off by more than half its tolerance is stiffened ×100 "
       "and the solve resumed, as for goal.end_effector",
       ConfigKey::Kind::kSection},
      {"end_effector_waypoints.K.time", "required", "[s] from the start, in [0, duration]"},
      {"end_effector_waypoints.K.position", "required", "[x, y, z] in the base frame [m]"},
      {"end_effector_waypoints.K.orientation", "none",
       "a unit quaternion [qx, qy, qz, qw], as `goal.end_effector.orientation`"},
      {"end_effector_waypoints.K.rpy", "none", "roll, pitch, yaw [rad] instead"},
      {"end_effector_waypoints.K.free_axis", "none", "`x`, `y` or `z`, as for goal.end_effector"},
      {"end_effector_waypoints.K.tolerance", "", "what `waypoints_reached` allows",
       ConfigKey::Kind::kSection},
      {"end_effector_waypoints.K.tolerance.position", "`requirements.tip_tolerance`", "[m]"},
      {"end_effector_waypoints.K.tolerance.orientation", "0.01", "[rad]"},
      {"end_effector_waypoints.K.covariance", "1e-8", "σ² [m²] of its position residual"},
      {"end_effector_waypoints.K.orientation_covariance", "1e-6", "σ² [rad²] of its rotation"},
      {"end_effector_path", "none",
       "a timed tip path the tip follows: an end-effector factor (position, or SE(3) pose with "
       "orientations) on every support and interpolated state in the path's time span (with "
       "`interpolated_per_interval: 0`, on 8 points per interval of its own), the target "
       "interpolated between the points; the manipulability factors then act in the path's null "
       "space. The initial trajectory is inverse kinematics along the path from the start "
       "configuration. `path_tracked` checks the dense samples (max and RMS in the report); a "
       "path missed by more than half its tolerance is stiffened ×100 and the solve resumed. "
       "Without `trajectory.duration` the duration is the path's last time; `auto`, retiming and "
       "`goal.end_effector` do not apply. A path that moves at t = 0 needs the arm moving: unless "
       "`start.velocity` is given, it is held at the least joint velocity that moves the tip with "
       "the path (J⁺ẋ); at the end, `goal.velocity` is free unless given. A report warning says "
       "when the arm moves at either end",
       ConfigKey::Kind::kSection},
      {"end_effector_path.points", "required (or `file`)",
       "rows [t, x, y, z] or [t, x, y, z, qx, qy, qz, qw]: time [s] from the start, strictly "
       "increasing, in [0, duration]; position in the base frame [m]; optional unit quaternion"},
      {"end_effector_path.file", "none",
       "the same rows from a CSV or whitespace-separated file (relative to this file; a header "
       "line of names, blank lines and `#` comments are skipped)"},
      {"end_effector_path.interpolation", "`linear`",
       "between points the target moves at constant velocity (orientation by slerp)"},
      {"end_effector_path.free_axis", "none",
       "`x`, `y` or `z`: with orientations, hold only that tool axis (as for goal.end_effector)"},
      {"end_effector_path.tolerance", "", "what `path_tracked` allows", ConfigKey::Kind::kSection},
      {"end_effector_path.tolerance.position", "`requirements.tip_tolerance`", "[m]"},
      {"end_effector_path.tolerance.orientation", "0.01", "[rad]"},
      {"end_effector_path.covariance", "1e-8", "σ² [m²] of each point's position residual"},
      {"end_effector_path.orientation_covariance", "1e-6", "σ² [rad²] of its rotation residual"},
      {"end_effector", "none",
       "deprecated (a warning says so): one tip position on a support state, by index; "
       "`end_effector_waypoints` takes a time instead. r = (p_tip − p_goal)/σ",
       ConfigKey::Kind::kSection},
      {"end_effector.position", "required", "[x, y, z] in the base frame [m]"},
      {"end_effector.index", "-1",
       "support state (−1: the last); its position must not be `fixed` (set `goal.fixed: false`, "
       "the goal configuration then acts as a soft prior)"},
      {"end_effector.covariance", "1e-8",
       "σ² [m²] (σ = 0.1 mm: stiff against the manipulability pull)"},
      {"limits", "", "GPMP2-style hinges on support and interpolated states",
       ConfigKey::Kind::kSection},
      {"limits.position", "true",
       "joint position hinges (URDF limits), and each support state's positions as hard bounds "
       "at the limits (Ceres parameter bounds, docs/method.md §7)"},
      {"limits.velocity", "true",
       "joint speed hinges, and each support state's speeds as hard bounds (Ceres parameter "
       "bounds: LM's steps are projected onto them, docs/method.md §7)"},
      {"limits.interpolated", "true", "also on the interpolated states"},
      {"limits.covariance", "1e-6", "hinge variance (σ = 1e-3: stiff)"},
      {"limits.margin", "0",
       "μ ≥ 0 moved inside the position limits, for the interior of the trajectory (and "
       "waypoints, state priors): a given start or goal may lie in the margin or at a limit, and "
       "`position_limits` checks the limits themselves"},
      {"limits.velocity_margin", "0.03",
       "moved inside the speed limits [rad/s]: the hinge is soft, and between evaluation points "
       "the speed may overshoot it by up to 0.02 rad/s (measured on the Panda scenario; 0.01 was "
       "not enough there)"},
      {"limits.max_velocity", "URDF",
       "one number for all joints, or n values [rad/s]. Set it for joints whose URDF gives no "
       "`<limit>` (continuous joints may omit it): their speed is otherwise unbounded, and the "
       "report and `validate` warn"},
      {"limits.max_acceleration", "none",
       "one number for all joints, or n values [rad/s²]. A URDF carries no acceleration limits, so "
       "by default there are none (the report's `acceleration_limits` requirement says so). Set: "
       "a hinge on θ̈ at both ends of every interval between support states, where the GP's "
       "Hermite acceleration (linear in time there) has its extremes, so the bound holds on the "
       "whole continuous trajectory; `limits.retime` then also stretches time until no "
       "acceleration exceeds its limit (a stretch by s divides accelerations by s²)"},
      {"limits.acceleration_margin", "0.02",
       "moved inside the acceleration limits [rad/s²]: the hinge is soft"},
      {"limits.retime", "true",
       "where the optimum still overshoots a speed limit (the hinges are soft), stretch its time "
       "uniformly by the overshoot ratio (the peak speed found exactly: the Hermite velocity is "
       "quadratic between support states): the path and m along it are unchanged, every speed is "
       "divided by the factor (exact for the GP's Hermite interpolation), T grows. The report "
       "gives `retime_factor` and a warning. A stretch past 200000 output samples is not made (a "
       "warning says so, and `velocity_limits` fails). Only where the time is the planner's (no "
       "`trajectory.duration` key, or `auto`); never with a `trajectory.duration` given as a "
       "number, timed `end_effector_waypoints` or an `end_effector_path`, whose times are the "
       "task's: there the speed peaks get hinges of their own, the limit hinges are stiffened and "
       "the solve resumed until the limits hold, or the "
       "requirement fails. `false` keeps the optimum as it is and fails `velocity_limits` "
       "instead"},
      {"obstacles", "[]",
       "static obstacles in the base frame (docs/collision.md); a composite (a table: top and "
       "legs) is several entries",
       ConfigKey::Kind::kSection},
      {"obstacles.K.name", "`obstacle_K`",
       "unique; named in the report where the clearance is least"},
      {"obstacles.K.shape", "required",
       "`sphere` (`radius`), `box` (`size: [x, y, z]`, side lengths, centred), `cylinder` or "
       "`capsule` (`radius`, `length` along local z, centred; a capsule adds hemispheres at the "
       "ends). Sizes 1e-6 … 1e3 m. Or `mesh` (`file`, `scale`) or `point_cloud` (`file`, "
       "`resolution`): docs/collision.md, \"Mesh and point-cloud obstacles\""},
      {"obstacles.K.file", "—",
       "mesh: STL, OBJ, COLLADA (.dae) or PLY; point_cloud: `.xyz` (x y z per line), `.ply` or "
       "`.pcd` (ASCII or binary). Relative to this file; at most 512 MB"},
      {"obstacles.K.scale", "1", "mesh: one factor or `[x, y, z]` applied to its vertices"},
      {"obstacles.K.resolution", "required for a point_cloud",
       "voxel side [m], 0.001 … 1: every cell holding a point becomes occupied"},
      {"obstacles.K.radius", "—", "sphere, cylinder, capsule: radius [m]"},
      {"obstacles.K.length", "—", "cylinder, capsule: length along local z [m]"},
      {"obstacles.K.size", "—", "box: side lengths [x, y, z] [m]"},
      {"obstacles.K.position", "[0, 0, 0]", "centre [m]"},
      {"obstacles.K.rpy", "[0, 0, 0]",
       "orientation, URDF convention R = Rz(yaw)·Ry(pitch)·Rx(roll) [rad]; or `quaternion: [x, y, "
       "z, w]` (normalised), not both"},
      {"obstacles.K.quaternion", "—", "orientation [x, y, z, w] (normalised), instead of `rpy`"},
      {"collision", "",
       "hinge factors max(0, ε − d)/σ per robot body (to its nearest obstacle) and per "
       "self-collision pair, active when there are obstacles or `self_pairs`",
       ConfigKey::Kind::kSection},
      {"collision.enabled", "true",
       "add the factors and the dense check (when there are obstacles or self pairs)"},
      {"collision.epsilon", "0.05", "ε [m], 0 … 10: the clearance the hinge asks for"},
      {"collision.self_epsilon", "0.01",
       "ε of the self-collision pairs [m], 0 … 10 (links two joints apart pass close by design)"},
      {"collision.covariance", "1e-6",
       "Σ_obs = σ² [m²] (σ = 1 mm, as stiff as the limit hinges; softer hinges let thin obstacles "
       "be tunnelled through, docs/results.md)"},
      {"collision.interpolated", "true",
       "also on the interpolated states (without them an arm can pass through a thin obstacle "
       "between support states)"},
      {"collision.self_pairs", "[]",
       "self-collision: `[[link, link], …]`, every body of one link against every body of the "
       "other; the links must be moved by joints at least two apart. Replaces the sampled pairs "
       "of `self_collision` and turns collision on without obstacles too. At most 256 bodies "
       "plus body pairs"},
      {"collision.self_collision", "`auto`",
       "without `self_pairs`, which link pairs are checked against each other: those at least "
       "two joints apart, less those in contact at the zero configuration and those that 2000 "
       "seeded random configurations within the limits never bring within 5 cm or always keep "
       "in contact (docs/collision.md). `auto`: when the "
       "bodies are the URDF's and there are obstacles; `true`: always (free space and "
       "`collision.bodies` too); `false`: none. A sampled pair in contact at the start or goal "
       "configuration is left out with a warning"},
      {"collision.check_step", "0.005",
       "the dense check samples so that no body's key point moves farther than this between "
       "samples [m]; it visits at most 2e7 configurations, and if it stops there, `collision_free` "
       "is not met and a warning says where it stopped"},
      {"collision.ignore_links", "[]",
       "chain links whose URDF collision geometry is left out on purpose. A link whose "
       "`<collision>` elements give no body is an error naming the link and the URDF while "
       "collision is active, unless it is listed here or `collision.bodies` replaces the URDF's "
       "bodies"},
      {"collision.check_geometry", "bodies",
       "what the dense check after solving measures against the obstacles: `bodies` (the "
       "factors' spheres and capsules, which contain the meshes they were fitted to) or "
       "`meshes` (the URDF's collision meshes themselves, FCL's exact distance; links without "
       "meshes by their bodies). report.json's `min_clearance.geometry` says which"},
      {"collision.fit", "",
       "spheres and capsules fitted to each link's `<collision>` meshes: every mesh vertex inside "
       "their union (docs/collision.md)",
       ConfigKey::Kind::kSection},
      {"collision.fit.max_bodies", "4", "bodies per link, 1 … 8"},
      {"collision.fit.volume_ratio", "1.5",
       "stop splitting a link's bodies once their volume is within this multiple of the mesh's, "
       "1 … 100"},
      {"collision.fit.padding", "0", "added to every fitted radius [m], 0 … 0.1"},
      {"collision.bodies", "the URDF's",
       R"md(robot bodies replacing the URDF's collision elements: a list of `{link, shape: sphere \| capsule, radius, length, position, rpy \| quaternion, name}` in the link frame (at most 32))md"},
      {"collision.bodies.K.link", "required", "the chain link the body moves with"},
      {"collision.bodies.K.shape", "required", "`sphere` or `capsule`"},
      {"collision.bodies.K.radius", "required", "[m]"},
      {"collision.bodies.K.length", "0", "capsule: length along local z [m]"},
      {"collision.bodies.K.position", "[0, 0, 0]", "centre in the link frame [m]"},
      {"collision.bodies.K.rpy", "[0, 0, 0]", "orientation in the link frame [rad]"},
      {"collision.bodies.K.quaternion", "—", "orientation [x, y, z, w], instead of `rpy`"},
      {"collision.bodies.K.name", "the link", "named in the report where the clearance is least"},
      {"initialization", "`auto`",
       "`auto`: `planner` where there are `obstacles` (and collision checking is on) and a goal "
       "configuration or tip goal to plan to, else `straight_line`; the report names the one "
       "used. `straight_line` (θ̇ = (θ_goal − θ_start)/T); `{method: waypoints, waypoints: [[…], "
       "…]}`: "
       "piecewise linear through the interior joint-space waypoints, equal time per segment; or "
       "`{method: planner}`: a collision-free path from OMPL's RRT-Connect (needs `obstacles`), "
       "simplified, timed by joint-space arc length at rest at both ends (u = L·(3s² − 2s³), s = "
       "t/T)",
       ConfigKey::Kind::kSection},
      {"initialization.method", "`auto`",
       "`auto`, `straight_line`, `waypoints` or `planner` (the forms above); `initialization: "
       "straight_line` is short for `{method: straight_line}`"},
      {"initialization.waypoints", "—",
       "with `method: waypoints`: the interior joint-space waypoints, a list of n-vectors"},
      {"initialization.ik_solutions", "20",
       "with `goal.end_effector`: the distinct IK solutions to score (1 … 1000; multi-start damped "
       "least squares within the joint limits, at most 20 starts per solution, solutions at least "
       "0.1 rad apart)"},
      {"initialization.candidates", "3",
       "with `method: planner`: how many planner seeds (`planner.seed`, `planner.seed` + 1, …) "
       "may each start a solve, beside the straight line, on `solver.threads` workers, in waves "
       "of two (the first seed with the straight line first; the default fills two waves); after a "
       "wave that gave a plan "
       "meeting every requirement with min m ≥ 0.1·m_max, no further seed starts. The plan "
       "returned is the best of those that meet every requirement: among those whose min m is "
       "at least half the largest min m, the one with the highest m avg (1 … 64; 1 is the "
       "single seed and no straight line). The report lists every candidate solved"},
      {"initialization.ik_seed", "1",
       "seeds the IK starts: the same seed gives the same solutions, and the first K of K' > K"},
      {"initialization.planner.seed", "1",
       "seeds every random generator of the planner and simplifier: the same seed gives the same "
       "path"},
      {"initialization.planner.max_iterations", "20000",
       "RRT-Connect iterations before giving up (a count, not a time, so that the result does not "
       "depend on the machine)"},
      {"initialization.planner.clearance", "0.02",
       "a configuration is valid when every body is farther than this from every obstacle and "
       "no self-collision pair touches [m]. A start or goal nearer than this (a grasp beside "
       "its object) may still be left and reached: within 0.5 rad (joint space) of it the "
       "clearance asked for ramps up from half its own. RRT-Connect searches at this clearance "
       "for half of `max_iterations`; when it finds no path there, it searches for "
       "`max_iterations` more at half the clearance (the `initial_path_found` detail says "
       "so)"},
      {"initialization.planner.resolution", "0.01",
       "joint-space step (L2, rad) between the states checked along an edge; with the clearance it "
       "bounds what an edge can cut (0.01 rad moves a point 1.3 m out by 1.3 cm)"},
      {"baselines", "",
       "gains of the Table I baselines (docs/baselines.md); the defaults are the best of the Table "
       "I sweep",
       ConfigKey::Kind::kSection},
      {"baselines.zhang_qp.kappa", "200", "the Zhang QP gain κ ≥ 0"},
      {"baselines.zhang_qp.beta", "0.5", "the Zhang QP gain β [1/s]"},
      {"baselines.zhang_qp.mu", "5", "the Zhang QP gain μ [1/s]"},
      {"baselines.zhang_qp.tracking_gain", "10",
       "tracking an `end_effector_path`: the gain on the tip error added to the path's velocity "
       "[1/s], 0 … 1/output.dt (the error then shrinks monotonically)"},
      {"baselines.chiaverini_dls.gain", "0.25", "the DLS gain K_p [1/s]"},
      {"baselines.chiaverini_dls.beta", "0", "the DLS gain β"},
      {"baselines.chiaverini_dls.epsilon", "0.2", "the DLS singular-value threshold ε"},
      {"baselines.chiaverini_dls.lambda_max", "0.2", "the DLS largest damping λ_max"},
      {"planner", "`gp_manipulability`",
       R"md(`gp_manipulability` (this library's optimiser), or a Table I baseline, `zhang_qp` or `chiaverini_dls` (docs/baselines.md): a velocity controller stepped at `output.dt` from the start until the tip is within `requirements.tip_tolerance` of the goal (`goal.end_effector`, or the goal configuration's tip) or 5·duration (at least 50 s) has passed, with the same speed limits. Its run is the output trajectory (and the report's "initial" too), judged by the same requirements as the optimiser's (docs/method.md §13): the tip goal is `end_effector_reached`, and `converged` means the tip was reached within the step budget. Obstacles are not seen by the baselines, but the dense check is applied to their runs all the same. A velocity controller leaves at its first command, so a baseline needs `start.velocity: free`)md",
       ConfigKey::Kind::kSection},
      {"solver", "", "Ceres Levenberg–Marquardt", ConfigKey::Kind::kSection},
      {"solver.max_iterations", "200",
       "stopping here before convergence fails the `converged` requirement (status "
       "`not_converged`, exit 1, and a warning)"},
      {"solver.threads", "0",
       "worker threads for the candidate solves (`initialization.candidates`); 0: one per core. "
       "The result does not depend on it"},
      {"solver.accept_early_stop", "false",
       "`true` accepts a solve stopped at `max_iterations` (or another limit) as converged, e.g. "
       "for real-time replanning with a small budget; the warning stays"},
      {"solver.coarse_to_fine", "true",
       "above 41 support states, solve first on a grid 4× coarser (recursively, down to 41 or "
       "fewer) and start from its optimum resampled onto the full grid: LM's relative stopping "
       "test ends a fine solve from a poor start early (docs/results.md, \"Resolution\"). Not "
       "with `state_priors` or a top-level `end_effector.index`, whose support indices belong to "
       "the full grid"},
      {"solver.function_tolerance", "3e-4",
       "relative cost change that stops the solver: the speed–quality knob. On Table I, 3e-4 "
       "took about a fifth less time than 1e-4, for m avg under 1 % lower, on the UR10, the Panda "
       "and the iiwa14; 1e-3 took 6–18 % less again, but `panda_goal_config` lost 6 % of its m "
       "avg (docs/results.md, \"Table I\")"},
      {"solver.gradient_tolerance", "1e-10",
       "Ceres' gradient tolerance: the solver stops when the largest component of the (projected) "
       "gradient is below it"},
      {"solver.parameter_tolerance", "1e-8",
       "Ceres' parameter tolerance: the solver stops when a step is shorter than this relative to "
       "the parameters' size"},
      {"solver.initial_trust_region_radius", "3e2",
       "LM's first trust-region radius, 1e-6 to 1e16 (the first damping is its inverse). Ceres' "
       "default 1e4 makes the first step nearly Gauss–Newton; from it, the steps projected onto "
       "the speed bounds were cut short by the line search (Table I: 52 against 37.5 median "
       "iterations, and one scenario stopped after 3). Obstacle hinges only act within ε, so "
       "from a planner's collision-free path a long first step can jump through an obstacle "
       "that the linearisation does not see; Fig. 4 starts at 0.5 (docs/results.md). With "
       "`coarse_to_fine`, it is the first radius of the coarsest level; each finer level starts "
       "at the radius where the coarser one stopped (capped at this value where obstacles are "
       "active)"},
      {"solver.linear_solver", "`auto`",
       "`auto`, `dense_qr`, `dense_normal_cholesky`, `sparse_normal_cholesky`. `auto`: dense "
       "normal equations up to 48 parameters, sparse Cholesky above (measured below)"},
      {"output", "", "", ConfigKey::Kind::kSection},
      {"output.dt", "0.02",
       "step of the dense samples in the outputs and report [s] (`--dt` overrides); at most 200000 "
       "samples"},
      {"output.viewer", "true",
       "write `scene.json` and `viewer.html` (a self-contained 3-D viewer of the plan, "
       "docs/viewer.md) beside the other outputs; `false` leaves both out"},
      {"requirements", "",
       "checked after solving; any unmet one is exit code 1 (the list and the status rule: "
       "docs/method.md §13)",
       ConfigKey::Kind::kSection},
      {"requirements.boundary_tolerance", "0.01",
       R"md(max \|θ(0) − start\| and \|θ(T) − goal\| for `fixed` positions, and max \|θ̇(0) − start.velocity\|, \|θ̇(T) − goal.velocity\| for held velocities (a soft prior or `free` is the user's choice))md"},
      {"requirements.tip_tolerance", "0.001", "max tip distance to `end_effector.position` [m]"},
      {"requirements.limit_tolerance", "0.001",
       "allowed excess over position and speed limits, at the exact extremes of the continuous "
       "trajectory (docs/method.md §12), whatever `output.dt`"},
      {"requirements.min_clearance", "0",
       "with obstacles: the least clearance the dense check must find [m] (`collision_free`); a "
       "start or goal configuration closer than this to an obstacle (or a self-collision pair) is "
       "refused before solving"},
  };
  return keys;
}

std::vector<std::string> AllowedKeys(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> names;
  auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const ConfigKey& key : ConfigSchema()) {
    if (key.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.path.substr(prefix.size());
    if (rest == "*") {
      for (const std::string& name : AllowedKeys(key.same_as)) add(name);
    } else if (!rest.empty()) {
      add(rest.substr(0, rest.find('.')));
    }
  }
  return names;
}

std::string ConfigKeyTable() {
  std::string table = "| key | default | meaning |\n|---|---|---|\n";
  for (const ConfigKey& key : ConfigSchema()) {
    const std::string name =
        key.kind == ConfigKey::Kind::kSection ? "**" + key.path + "**" : "`" + key.path + "`";
    const std::string value =
        key.kind == ConfigKey::Kind::kSameAs ? "as `" + key.same_as + ".*`" : key.default_text;
    const auto cell = [](const std::string& text) { return text.empty() ? " " : " " + text + " "; };
    table += "|" + cell(name) + "|" + cell(value) + "|" + cell(key.doc) + "|\n";
  }
  return table;
}

}  // namespace manipopt
