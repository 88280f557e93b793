dvlc_test(NAME test_perception
  SOURCES test_colour_blobs.cpp test_minimap_reader.cpp test_grounding.cpp test_euclidean_clusters.cpp
  DEPS dvlc_onboard_perception)
