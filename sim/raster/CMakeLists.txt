mmvo_library(sim_raster
  SOURCES osmesa_view.cc
  DEPS sim_world mmvo_io mmvo_geometry PkgConfig::OSMESA)
mmvo_test(raster_test SOURCES osmesa_view_test.cc DEPS sim_raster sim_source sim_testing)
