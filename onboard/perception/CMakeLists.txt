# image_analysis.hpp includes onboard/reasoning/contracts.hpp for its plain
# structs (BoundingBox), which needs nlohmann/json's headers; perception does
# not link dvlc_onboard_reasoning (reasoning depends on perception).
dvlc_library(NAME dvlc_onboard_perception PUBLIC_DEPS dvlc_onboard_mapping nlohmann_json::nlohmann_json PRIVATE_DEPS dvlc_pcl)
