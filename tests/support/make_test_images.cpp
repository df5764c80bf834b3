// Writes the large site images the tests share (tests/support/test_images.h), once a
// run: CTest's fixture runs this before the suites that read them.
#include <cstdio>
#include <exception>

#include "test_images.h"

int main() {
    try {
        std::printf("%s\n%s\n", haulpath::test::orthophoto_20000().c_str(), haulpath::test::photo_4096().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_test_images: %s\n", e.what());
        return 1;
    }
}
