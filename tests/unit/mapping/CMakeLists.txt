dvlc_test(NAME test_mapping
  SOURCES test_map_delta_codec.cpp test_occupancy_mapper.cpp test_room_segmentation.cpp
          test_geometric_candidates.cpp test_minimap_renderer.cpp test_unseen_rooms.cpp
  DEPS dvlc_onboard_mapping dvlc_onboard_exploration)
dvlc_test(NAME test_mapper_reference
  SOURCES test_mapper_reference.cpp
  DEPS dvlc_onboard_mapping dvlc_octomap)
