mmvo_library(mmvo_io SOURCES image.cc trajectory.cc atomic_dir.cc estimate_folder.cc text_file.cc
  DEPS mmvo_geometry PNG::PNG)
mmvo_test(io_test SOURCES image_test.cc trajectory_test.cc atomic_dir_test.cc estimate_folder_test.cc
  DEPS mmvo_io)
