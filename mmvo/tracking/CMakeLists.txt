# Motion labels over time: key frames, the window vote, cluster-to-label association, kNN labels
# of new points and the label registry.
mmvo_library(mmvo_tracking
  SOURCES window_vote.cc label_registry.cc cluster_association.cc knn_labels.cc label_evidence.cc
          reidentify.cc motion_scan.cc label_split.cc label_tracker.cc focus_regions.cc
  DEPS mmvo_segmentation mmvo_frontend mmvo_io mmvo_geometry)
mmvo_test(tracking_test
  SOURCES window_vote_test.cc label_registry_test.cc cluster_association_test.cc
          knn_labels_test.cc label_evidence_test.cc reidentify_test.cc motion_scan_test.cc
          label_split_test.cc label_tracker_test.cc focus_regions_test.cc
  DEPS mmvo_tracking)
