mmvo_library(mmvo_segmentation
  SOURCES correspondence.cc sequential_ransac.cc synthetic_correspondences.cc
  DEPS mmvo_geometry mmvo_io)
mmvo_test(segmentation_test SOURCES correspondence_test.cc sequential_ransac_test.cc
  DEPS mmvo_segmentation)
