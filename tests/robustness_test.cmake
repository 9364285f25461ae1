# robustness_test runs polar_refine (FAR_POLAR_BINARY_DIR/bin/polar_refine).
add_dependencies(robustness_test polar_refine)
