mmvo_library(sim_motion
  SOURCES profile.cc smooth_path.cc path_trajectory.cc robot_motion.cc lead_motion.cc
          mover_motion.cc
  DEPS sim_scenario mmvo_io mmvo_geometry)
mmvo_test(motion_test
  SOURCES motion_test.cc mover_motion_test.cc path_test.cc
  DEPS sim_motion
  LABELS unit)
