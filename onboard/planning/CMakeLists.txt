dvlc_library(NAME dvlc_onboard_planning PUBLIC_DEPS dvlc_onboard_mapping PRIVATE_DEPS Ceres::ceres dvlc_ompl Eigen3::Eigen)
