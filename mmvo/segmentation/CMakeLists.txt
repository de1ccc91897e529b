mmvo_library(mmvo_segmentation
  SOURCES correspondence.cc hypotheses.cc j_linkage.cc linkage.cc model_selection.cc
    permutation_segmenter.cc preference_clustering.cc segmenter.cc sequential_ransac.cc
    synthetic_correspondences.cc t_linkage.cc
  DEPS mmvo_geometry mmvo_io)
mmvo_test(segmentation_test
  SOURCES correspondence_test.cc hypotheses_test.cc linkage_test.cc model_selection_test.cc
    permutation_segmenter_test.cc preference_clustering_test.cc segmenter_test.cc
    sequential_ransac_test.cc synthetic_correspondences_test.cc t_linkage_test.cc
  DEPS mmvo_segmentation)
