# farTopology_test exercises the private Far topology (far_polar/src/farTopology.h).
target_include_directories(farTopology_test PRIVATE "${PROJECT_SOURCE_DIR}/far_polar/src")
