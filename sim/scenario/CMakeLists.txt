mmvo_library(sim_scenario
  SOURCES yaml_fields.cc yaml_writer.cc scenario_schema.cc scenario_fields.cc floor_plan_parse.cc
          scenario_parse.cc scenario_write.cc
  DEPS mmvo_geometry yaml-cpp sim_texture)
mmvo_test(scenario_test
  SOURCES yaml_fields_test.cc scenario_test.cc scenario_errors_test.cc scenario_range_test.cc
  DEPS sim_scenario
  LABELS unit)
