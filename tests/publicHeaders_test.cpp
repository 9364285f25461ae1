//
// The public headers as a client meets them: the umbrella header includes
// every one (checked here), and each compiles alone under C++14
// (publicHeaders_test.cmake builds one translation unit per header before
// this test links).
//
#include "far_polar/far_polar.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string readFile(std::string const& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST(PublicHeaders, UmbrellaHeaderIncludesEveryPublicHeader) {
    std::string umbrella =
        readFile(std::string(FAR_POLAR_SOURCE_DIR) + "/far_polar/include/far_polar/far_polar.h");
    ASSERT_FALSE(umbrella.empty());
    std::stringstream list(FAR_POLAR_PUBLIC_HEADERS);
    std::string h;
    int checked = 0;
    while (std::getline(list, h, ',')) {
        if (h == "far_polar/far_polar.h" || h.find("/internal/") != std::string::npos)
            continue;
        EXPECT_NE(umbrella.find("#include \"" + h + "\""), std::string::npos)
            << h << " is missing from far_polar/far_polar.h";
        ++checked;
    }
    EXPECT_GT(checked, 10);
}

TEST(PublicHeaders, UmbrellaHeaderGivesTheFarShapedEntryPoints) {
    // Compiles only if the umbrella header declares them.
    far_polar::PolarRefinerFactory::Options options;
    EXPECT_EQ(options.schemeType, OpenSubdiv::Sdc::SCHEME_CATMARK);
    EXPECT_EQ(sizeof(far_polar::TopologyLevel), sizeof(void*));
}
