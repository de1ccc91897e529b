#Coordinate conversion : one odometry per object label, the body frame from its points, and the
#objects' trajectories in the ground frame.
mmvo_library(mmvo_conversion SOURCES face_heading.cc face_centre.cc floor_motion.cc object_origin.cc object_track.cc object_tracker.cc
                 travel_heading.cc DEPS
                 mmvo_odometry mmvo_io mmvo_geometry)
    mmvo_test(
        conversion_test SOURCES face_heading_test.cc face_centre_test.cc floor_motion_test.cc object_origin_test.cc object_track_test.cc
                 travel_heading_test.cc DEPS mmvo_conversion)
