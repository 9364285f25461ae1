# polarStep_test exercises the private step (far_polar/src/polarStep.h).
target_include_directories(polarStep_test PRIVATE "${PROJECT_SOURCE_DIR}/far_polar/src")
