//
// app_openmesh IN.obj LEVEL -- uses the installed far_polar::openmesh: reads
// IN.obj, converts it to an OpenMesh PolyMesh (OpenMesh's default float
// traits) and subdivides it with PolarSubdividerT. Prints "vertices N faces F poles P".
//
#include <far_polar/error.h>
#include <far_polar/objIO.h>
#include <far_polar/openmesh.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: app_openmesh IN.obj LEVEL\n");
        return 2;
    }
    try {
        OpenMesh::PolyMesh_ArrayKernelT<> mesh;
        far_polar::ToOpenMesh(far_polar::ReadObj(argv[1]), mesh);
        far_polar::PolarSubdividerT<OpenMesh::PolyMesh_ArrayKernelT<>> subdivide;
        subdivide.attach(mesh);
        if (!subdivide((size_t)std::atoi(argv[2])))
            return 1;
        subdivide.detach();
        std::printf("vertices %d faces %d poles %d\n", (int)mesh.n_vertices(),
                    (int)mesh.n_faces(), subdivide.GetNumPoles());
    } catch (far_polar::Error const& e) {
        std::fprintf(stderr, "app_openmesh: %s\n", e.what());
        return 2;
    }
    return 0;
}
