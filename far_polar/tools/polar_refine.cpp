//
// polar_refine -- refine an OBJ with C^2 polar subdivision (or plain Far
// Catmull-Clark), write the level-L mesh and report the poles (--help).
// The tool is far_polar::RunPolarRefine() (far_polar/polarRefineTool.h).
//
#include "far_polar/polarRefineTool.h"

#include <iostream>

int main(int argc, char** argv) {
    return far_polar::RunPolarRefine({argv + 1, argv + argc}, std::cout, std::cerr);
}
