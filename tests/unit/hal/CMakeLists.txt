dvlc_test(NAME test_hal SOURCES test_object_vocabulary.cpp test_arm_model.cpp DEPS dvlc_hal)
