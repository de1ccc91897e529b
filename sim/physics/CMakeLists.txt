mmvo_library(sim_physics
  SOURCES clearance.cc collision_check.cc physics_movers.cc traffic.cc
  DEPS sim_world sim_motion sim_scenario sim_texture mmvo_io ${BULLET_LIBRARIES})
target_include_directories(sim_physics PUBLIC ${BULLET_INCLUDE_DIRS})
mmvo_test(physics_test SOURCES collision_check_test.cc physics_movers_test.cc traffic_test.cc DEPS sim_physics sim_source sim_testing)
